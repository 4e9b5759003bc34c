#include "server/grpc/rpc_call.h"

#include "absl/strings/str_cat.h"
#include "google/rpc/status.pb.h"
#include "gtest/gtest.h"
#include "ltlcodegen/v1/planner.pb.h"
#include "nlohmann/json.hpp"

namespace ltlcg::server {
namespace {

TEST(BearerMatches, ExactTokenOnly) {
  EXPECT_TRUE(BearerMatches("Bearer s3cret", "s3cret"));
  EXPECT_FALSE(BearerMatches("Bearer s3creT", "s3cret"));
  EXPECT_FALSE(BearerMatches("bearer s3cret", "s3cret"));
  EXPECT_FALSE(BearerMatches("Bearer s3cret ", "s3cret"));
  EXPECT_FALSE(BearerMatches("Bearer s3cre", "s3cret"));
  EXPECT_FALSE(BearerMatches("", "s3cret"));
  EXPECT_FALSE(BearerMatches("Basic s3cret", "s3cret"));
}

TEST(LogField, EscapesEveryStringSoTheLineStaysOneJsonObject) {
  const std::string nasty = "dir \"x\"\\y\n\tz\x01 \xff";
  const std::string line =
      absl::StrCat("{\"msg\":\"t\"", LogField("path", nasty), LogField("n", std::int64_t{-3}),
                   LogField("on", true), LogField("lit", "text"), "}");
  auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  ASSERT_FALSE(j.is_discarded()) << line;
  EXPECT_EQ(j.size(), 5u) << "no field injected: " << line;
  // Valid UTF-8 survives exactly; the invalid byte becomes U+FFFD.
  EXPECT_EQ(j["path"], "dir \"x\"\\y\n\tz\x01 \xef\xbf\xbd");
  EXPECT_EQ(j["n"], -3);
  EXPECT_EQ(j["on"], true);
  EXPECT_EQ(j["lit"], "text") << "a literal must not turn into a bool";
  EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(StatusMapping, CodesAndMessagesTravel) {
  EXPECT_TRUE(ToGrpc(absl::OkStatus()).ok());
  auto s = ToGrpc(absl::NotFoundError("no session 'x'"));
  EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(s.error_message(), "no session 'x'");
  EXPECT_EQ(ToGrpc(absl::ResourceExhaustedError("")).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(ToGrpc(absl::DeadlineExceededError("")).error_code(),
            grpc::StatusCode::DEADLINE_EXCEEDED);
}

TEST(StatusMapping, InfeasibleCarriesTheDiagnosisInDetails) {
  auto s = InfeasibleStatus("the map has no 'tv'", "F tv");
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(s.error_message().find("the map has no 'tv'"), std::string::npos);
  google::rpc::Status rich;
  ASSERT_TRUE(rich.ParseFromString(s.error_details()));
  ASSERT_EQ(rich.details_size(), 1);
  ltlcodegen::v1::PlanDiagnosis d;
  ASSERT_TRUE(rich.details(0).UnpackTo(&d));
  EXPECT_EQ(d.diagnosis(), "the map has no 'tv'");
  EXPECT_EQ(d.formula(), "F tv");
}

}  // namespace
}  // namespace ltlcg::server
