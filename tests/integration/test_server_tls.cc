// TLS end to end: ltlcg-server with --tls_cert / --tls_key (the test-only self-signed pair in
// tests/data/tls), the operator CLI connecting with --tls_ca: health and a real RPC succeed
// over TLS, a plaintext client is refused, and a half-configured server does not start.
#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

const std::string kTlsDir = std::string(LTLCG_SOURCE_DIR) + "/tests/data/tls/";

TEST(ServerTls, HealthAndRpcsOverTlsPlaintextRefused) {
  auto server = testing::Process::Start(
      {{Bin("ltlcg-server"), "--listen=127.0.0.1:0", "--metrics_listen=127.0.0.1:0",
        "--tls_cert=" + kTlsDir + "server.crt", "--tls_key=" + kTlsDir + "server.key"}});
  ASSERT_TRUE(server.ok()) << server.status();
  auto port = (*server)->WaitForListeningPort(20s);
  ASSERT_TRUE(port.ok()) << port.status();
  const std::string target = "127.0.0.1:" + std::to_string(*port);

  ToolRun health = RunTool(
      {Bin("ltlcg"), "health", "--target", target, "--tls_ca", kTlsDir + "server.crt", "--json"});
  EXPECT_EQ(health.status.exit_code, 0) << health.err;
  EXPECT_NE(health.out.find("SERVING"), std::string::npos) << health.out;

  ToolRun created = RunTool({Bin("ltlcg"), "session", "create", "--name", "over-tls", "--target",
                             target, "--tls_ca", kTlsDir + "server.crt", "--json"});
  ASSERT_EQ(created.status.exit_code, 0) << created.err;
  auto j = nlohmann::json::parse(created.out, nullptr, false);
  ASSERT_TRUE(j.is_object() && j.contains("session_id")) << created.out;
  EXPECT_FALSE(j["session_id"].get<std::string>().empty());

  // A plaintext client cannot talk to the TLS port.
  ToolRun plain = RunTool({Bin("ltlcg"), "health", "--target", target, "--timeout", "3"});
  EXPECT_NE(plain.status.exit_code, 0) << plain.out;

  // The start-up log says TLS is on.
  const testing::ExitStatus stopped = (*server)->Terminate(15s);
  EXPECT_EQ(stopped.exit_code, 0);
  EXPECT_NE((*server)->ReadStderr().find("\"tls\":true"), std::string::npos)
      << (*server)->ReadStderr();
}

TEST(ServerTls, CertificateWithoutKeyIsAConfigurationError) {
  ToolRun r = RunTool({Bin("ltlcg-server"), "--listen=127.0.0.1:0", "--metrics_listen=127.0.0.1:0",
                       "--tls_cert=" + kTlsDir + "server.crt"});
  EXPECT_NE(r.status.exit_code, 0);
  EXPECT_NE(r.err.find("--tls_cert and --tls_key go together"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ltlcg::server_test
