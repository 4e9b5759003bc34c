// CreateOpenAiBackend's validation and URL building; the HTTP paths are exercised against
// ltlcg-mock-llm in tests/integration/test_llm_http.cc.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

#include "core/llm/openai_backend.h"

namespace ltlcg::llm {
namespace {

TEST(ChatCompletionsUrl, OpenAiAndAzureShapes) {
  OpenAiConfig c;
  c.base_url = "http://127.0.0.1:8080/v1/";
  EXPECT_EQ(ChatCompletionsUrl(c), "http://127.0.0.1:8080/v1/chat/completions");
  c.base_url = "https://res.openai.azure.com";
  c.azure = true;
  c.model = "my-deploy";
  c.azure_api_version = "2024-06-01";
  EXPECT_EQ(ChatCompletionsUrl(c),
            "https://res.openai.azure.com/openai/deployments/my-deploy/chat/completions"
            "?api-version=2024-06-01");
}

TEST(CreateOpenAiBackend, ValidatesTheConfiguration) {
  OpenAiConfig c;
  c.api_key_env = "";  // keep the test independent of the environment
  c.base_url = "ftp://x";
  EXPECT_EQ(CreateOpenAiBackend(c).status().code(), absl::StatusCode::kInvalidArgument);
  c.base_url = "http://host/v1 withspace";
  EXPECT_EQ(CreateOpenAiBackend(c).status().code(), absl::StatusCode::kInvalidArgument);
  c.base_url = "http://127.0.0.1:1/v1";
  c.model = "";
  EXPECT_EQ(CreateOpenAiBackend(c).status().code(), absl::StatusCode::kInvalidArgument);
  c.model = "m";
  c.retry.max_attempts = 0;
  EXPECT_EQ(CreateOpenAiBackend(c).status().code(), absl::StatusCode::kInvalidArgument);
  c.retry.max_attempts = 2;
  c.total_timeout = std::chrono::milliseconds(0);
  EXPECT_EQ(CreateOpenAiBackend(c).status().code(), absl::StatusCode::kInvalidArgument);
  c.total_timeout = std::chrono::seconds(1);
  auto ok = CreateOpenAiBackend(c);
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ((*ok)->model(), "m");
}

TEST(CreateOpenAiBackend, KeySourcesAndTheirErrors) {
  OpenAiConfig c;
  c.base_url = "http://127.0.0.1:1/v1";
  c.api_key_env = "";
  c.api_key_file = "/nonexistent/key";
  auto missing = CreateOpenAiBackend(c);
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("/nonexistent/key"), std::string::npos);

  c.api_key_file = "";
  c.api_key = "sk-abc\r\nX-Injected: 1";
  auto injected = CreateOpenAiBackend(c);
  EXPECT_EQ(injected.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(injected.status().message().find("sk-abc"), std::string::npos);  // never echoed

  const std::string path = ::testing::TempDir() + "/ltlcg_llm_key.txt";
  std::ofstream(path) << "sk-from-file  \n";
  c.api_key = "";
  c.api_key_file = path;
  EXPECT_TRUE(CreateOpenAiBackend(c).ok());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ltlcg::llm
