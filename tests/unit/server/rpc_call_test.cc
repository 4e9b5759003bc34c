#include "server/grpc/rpc_call.h"

#include "google/rpc/status.pb.h"
#include "gtest/gtest.h"
#include "ltlcodegen/v1/planner.pb.h"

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
