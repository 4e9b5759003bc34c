#include "server/grpc/durable_file.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "gtest/gtest.h"

namespace ltlcg::server {
namespace {

namespace fs = std::filesystem;

class DurableFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/ltlcg-durable-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(DurableFileTest, RoundTripsArbitraryBytes) {
  std::mt19937_64 rng(7);
  for (int n : {0, 1, 17, 4096, 100000}) {
    std::string body(n, '\0');
    for (auto& c : body) c = static_cast<char>(rng());
    ASSERT_TRUE(WriteRecordDurably(dir_, "r.session", body).ok());
    auto back = ReadRecord(dir_ + "/r.session");
    ASSERT_TRUE(back.ok()) << back.status();
    EXPECT_EQ(*back, body);
  }
  // No temporary file is left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(DurableFileTest, RejectsEveryTruncationAndAnyFlippedByte) {
  const std::string body = R"({"id":"x","map":"{\"cells\":[0,1,2]}"})";
  ASSERT_TRUE(WriteRecordDurably(dir_, "r.session", body).ok());
  std::ifstream in(dir_ + "/r.session", std::ios::binary);
  std::string full((std::istreambuf_iterator<char>(in)), {});
  const std::string path = dir_ + "/t.session";
  for (std::size_t cut = 0; cut < full.size(); ++cut) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << full.substr(0, cut);
    EXPECT_FALSE(ReadRecord(path).ok()) << "a record cut at " << cut << " bytes loaded";
  }
  for (std::size_t i = full.find('\n') + 1; i < full.size(); ++i) {
    std::string bad = full;
    bad[i] ^= 0x20;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
    auto r = ReadRecord(path);
    EXPECT_FALSE(r.ok()) << "flipped byte " << i << " not detected";
    if (!r.ok()) {
      EXPECT_EQ(r.status().code(), absl::StatusCode::kDataLoss);
    }
  }
}

TEST_F(DurableFileTest, OverwriteIsAtomicAndRemoveWorks) {
  ASSERT_TRUE(WriteRecordDurably(dir_, "a", "one").ok());
  ASSERT_TRUE(WriteRecordDurably(dir_, "a", "two").ok());
  EXPECT_EQ(*ReadRecord(dir_ + "/a"), "two");
  ASSERT_TRUE(RemoveRecordDurably(dir_, "a").ok());
  EXPECT_FALSE(fs::exists(dir_ + "/a"));
  EXPECT_TRUE(RemoveRecordDurably(dir_, "a").ok());  // absent is fine
  EXPECT_FALSE(WriteRecordDurably(dir_ + "/missing", "a", "x").ok());
}

}  // namespace
}  // namespace ltlcg::server
