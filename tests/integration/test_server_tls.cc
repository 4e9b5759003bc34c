// TLS end to end: ltlcg-server with --tls_cert / --tls_key (the test-only self-signed pair in
// tests/data/tls), the operator CLI connecting with --tls_ca: health and a real RPC succeed
// over TLS, a plaintext client is refused, the plaintext health-only endpoint for probes
// answers, and a half-configured server does not start.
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

// Probes that cannot do TLS (Docker's HEALTHCHECK, Kubernetes' gRPC probes) use the plaintext
// health endpoint of --health_listen, here set through its environment variable as the image
// sets it. It serves health and nothing else.
TEST(ServerTls, PlaintextHealthEndpointNextToTheTlsPort) {
  testing::ProcessOptions po;
  po.args = {Bin("ltlcg-server"), "--listen=127.0.0.1:0",
             "--metrics_listen=", "--tls_cert=" + kTlsDir + "server.crt",
             "--tls_key=" + kTlsDir + "server.key"};
  po.env = {{"LTLCG_HEALTH_LISTEN", "127.0.0.1:0"}};
  auto server = testing::Process::Start(po);
  ASSERT_TRUE(server.ok()) << server.status();
  auto port = (*server)->WaitForListeningPort(20s);
  ASSERT_TRUE(port.ok()) << port.status();
  auto health_line = (*server)->WaitForLine(R"(^health listening on 127\.0\.0\.1:([0-9]+)$)", 20s);
  ASSERT_TRUE(health_line.ok()) << health_line.status();
  const std::string health_target = "127.0.0.1:" + (*health_line)[1];
  ASSERT_NE(health_target, "127.0.0.1:" + std::to_string(*port));

  ToolRun plain = RunTool({Bin("ltlcg"), "health", "--target", health_target, "--timeout", "5"});
  EXPECT_EQ(plain.status.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out, "SERVING\n");
  // Only health: the planner is on the TLS port alone.
  ToolRun list =
      RunTool({Bin("ltlcg"), "session", "list", "--target", health_target, "--timeout", "5"});
  EXPECT_NE(list.status.exit_code, 0) << list.out;
  EXPECT_NE(list.err.find("UNIMPLEMENTED"), std::string::npos) << list.err;
  // The TLS port is unchanged: TLS clients get health there too.
  ToolRun tls = RunTool({Bin("ltlcg"), "health", "--target", "127.0.0.1:" + std::to_string(*port),
                         "--tls_ca", kTlsDir + "server.crt"});
  EXPECT_EQ(tls.status.exit_code, 0) << tls.err;

  const testing::ExitStatus stopped = (*server)->Terminate(15s);
  EXPECT_EQ(stopped.exit_code, 0) << (*server)->ReadStderr();
}

// 192.0.2.1 (TEST-NET-1) is no address of this machine, so it cannot be bound.
TEST(ServerTls, AHealthAddressThatCannotBeBoundStopsTheStart) {
  ToolRun r = RunTool({Bin("ltlcg-server"), "--listen=127.0.0.1:0",
                       "--metrics_listen=", "--health_listen=192.0.2.1:50052"});
  EXPECT_EQ(r.status.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--health_listen: cannot listen on 192.0.2.1:50052"), std::string::npos)
      << r.err;
}

TEST(ServerTls, CertificateWithoutKeyIsAConfigurationError) {
  ToolRun r = RunTool({Bin("ltlcg-server"), "--listen=127.0.0.1:0", "--metrics_listen=127.0.0.1:0",
                       "--tls_cert=" + kTlsDir + "server.crt"});
  EXPECT_NE(r.status.exit_code, 0);
  EXPECT_NE(r.err.find("--tls_cert and --tls_key go together"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ltlcg::server_test
