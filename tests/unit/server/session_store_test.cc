#include "server/grpc/session_store.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "core/map/map_json.h"
#include "gtest/gtest.h"
#include "server/grpc/durable_file.h"
#include "test_maps.h"

namespace ltlcg::server {
namespace {

namespace fs = std::filesystem;
using testing::Prepare;
using testing::RoomJson;

absl::StatusOr<std::shared_ptr<const plan::PreparedMap>> Loader(const std::string& json,
                                                                double margin) {
  auto grid = map::ParseMapJson(json);
  if (!grid.ok()) return grid.status();
  return plan::PrepareMap(std::make_shared<const map::SemanticGrid>(std::move(*grid)), margin);
}

class SessionStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/ltlcg-sessions-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  SessionStoreOptions Options() {
    SessionStoreOptions o;
    o.dir = dir_;
    return o;
  }
  std::string dir_;
};

TEST_F(SessionStoreTest, CreateGetListDelete) {
  SessionStore store(Options());
  std::size_t observed = 99;
  store.set_size_observer([&](std::size_t n) { observed = n; });
  auto a = store.Create("a", 0.5);
  auto b = store.Create("b", 0);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE((*a)->id(), (*b)->id());
  EXPECT_TRUE(IsValidSessionId((*a)->id()));
  EXPECT_EQ(observed, 2u);
  EXPECT_EQ(store.List().size(), 2u);
  auto got = store.Get((*a)->id());
  ASSERT_TRUE(got.ok());
  EXPECT_EQ((*got)->name(), "a");
  EXPECT_EQ((*got)->safety_margin(), 0.5);
  EXPECT_EQ(store.Get("../../etc/passwd").status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store.Get(std::string(32, 'f')).status().code(), absl::StatusCode::kNotFound);
  ASSERT_TRUE(store.Delete((*a)->id()).ok());
  EXPECT_EQ(store.Delete((*a)->id()).code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store.Get((*a)->id()).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(observed, 1u);
  EXPECT_EQ(store.Create("bad", -1).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(SessionStoreTest, LimitsRefuseAndChangeNothing) {
  SessionStoreOptions o = Options();
  o.max_sessions = 2;
  o.max_total_cells = 150;
  SessionStore store(o);
  auto a = store.Create("a", 0);
  auto b = store.Create("b", 0);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(store.Create("c", 0).status().code(), absl::StatusCode::kResourceExhausted);
  const std::string m100 = RoomJson(10, 10, 1, 1);
  ASSERT_TRUE(store.SetMap(**a, Prepare(m100), "grid_json", m100).ok());
  // 100 + 100 > 150: refused, b keeps no map.
  auto st = store.SetMap(**b, Prepare(m100), "grid_json", m100);
  EXPECT_EQ(st.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_EQ((*b)->map(), nullptr);
  // Replacing a's map counts a's old map as freed.
  const std::string m120 = RoomJson(12, 10, 1, 1);
  EXPECT_TRUE(store.SetMap(**a, Prepare(m120), "grid_json", m120).ok());
  EXPECT_EQ((*a)->map()->version, 2);
  // Deleting a frees its cells for b.
  ASSERT_TRUE(store.Delete((*a)->id()).ok());
  EXPECT_TRUE(store.SetMap(**b, Prepare(m100), "grid_json", m100).ok());
  // A deleted session cannot be given a map.
  EXPECT_EQ(store.SetMap(**a, Prepare(m100), "grid_json", m100).code(),
            absl::StatusCode::kNotFound);
}

// Create() writes its record outside the store's lock: concurrent creations must still never
// exceed the limit, and every acknowledged one is on disk.
TEST_F(SessionStoreTest, ConcurrentCreatesKeepTheLimit) {
  SessionStoreOptions o = Options();
  o.max_sessions = 5;
  SessionStore store(o);
  std::atomic<int> created{0}, refused{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 4; ++i) {
        auto s = store.Create("c", 0);
        if (s.ok()) {
          ++created;
        } else {
          EXPECT_EQ(s.status().code(), absl::StatusCode::kResourceExhausted) << s.status();
          ++refused;
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(created.load(), 5);
  EXPECT_EQ(refused.load(), 27);
  EXPECT_EQ(store.size(), 5u);
  SessionStore reloaded(o);
  ASSERT_TRUE(reloaded.Load(Loader, nullptr).ok());
  EXPECT_EQ(reloaded.size(), 5u);
}

TEST_F(SessionStoreTest, EveryAcknowledgedSessionSurvivesARestart) {
  std::vector<std::string> ids, maps;
  {
    SessionStore store(Options());
    for (int i = 0; i < 5; ++i) {
      auto s = store.Create("s" + std::to_string(i), 0.1 * i);
      ASSERT_TRUE(s.ok());
      ids.push_back((*s)->id());
      if (i % 2 == 0) {
        const std::string json = map::MapToJson(*Prepare(RoomJson(5 + i, 4, i, 1))->grid);
        ASSERT_TRUE(store.SetMap(**s, Prepare(json), "grid_json", json).ok());
        maps.push_back(json);
      } else {
        maps.push_back("");
      }
    }
    ASSERT_TRUE(store.Delete(ids[1]).ok());
    // No Flush: a crash right now must lose nothing that was acknowledged.
  }
  // A half-written upload (temporary file) and a damaged record are never loaded.
  std::ofstream(dir_ + "/." + ids[0] + ".session.tmp.1.0") << "LTLCG-RECORD v1 999";
  std::ofstream(dir_ + "/" + std::string(32, 'a') + ".session") << "LTLCG-RECORD v1 5 00\nabc";

  SessionStore store(Options());
  std::vector<std::string> problems;
  ASSERT_TRUE(store.Load(Loader, &problems).ok());
  ASSERT_EQ(problems.size(), 1u) << "the damaged record is reported";
  EXPECT_EQ(store.size(), 4u);
  EXPECT_FALSE(fs::exists(dir_ + "/." + ids[0] + ".session.tmp.1.0"));
  for (int i = 0; i < 5; ++i) {
    auto s = store.Get(ids[i]);
    if (i == 1) {
      EXPECT_FALSE(s.ok()) << "a deleted session came back";
      continue;
    }
    ASSERT_TRUE(s.ok()) << "session " << i << " lost";
    EXPECT_EQ((*s)->name(), "s" + std::to_string(i));
    EXPECT_DOUBLE_EQ((*s)->safety_margin(), 0.1 * i);
    if (maps[i].empty()) {
      EXPECT_EQ((*s)->map(), nullptr);
    } else {
      ASSERT_NE((*s)->map(), nullptr);
      EXPECT_EQ(map::MapToJson(*(*s)->map()->prepared->grid), maps[i]) << "map " << i;
      EXPECT_EQ((*s)->map()->version, 1);
    }
  }
}

TEST_F(SessionStoreTest, TtlEvictsIdleSessionsOnly) {
  SessionStoreOptions o = Options();
  o.ttl = absl::Seconds(10);
  SessionStore store(o);
  auto idle = store.Create("idle", 0);
  auto busy = store.Create("busy", 0);
  ASSERT_TRUE(idle.ok() && busy.ok());
  const absl::Time now = absl::Now();
  (*busy)->Touch(now + absl::Seconds(8));
  EXPECT_EQ(store.EvictExpired(now + absl::Seconds(5)), 0);
  EXPECT_EQ(store.EvictExpired(now + absl::Seconds(12)), 1);
  EXPECT_FALSE(store.Get((*idle)->id()).ok());
  EXPECT_TRUE(store.Get((*busy)->id()).ok());
  EXPECT_FALSE(fs::exists(dir_ + "/" + (*idle)->id() + ".session"));
}

TEST_F(SessionStoreTest, FlushKeepsAccessTimes) {
  std::string id;
  const absl::Time t = absl::FromUnixSeconds(2'000'000'000);
  {
    SessionStore store(Options());
    auto s = store.Create("x", 0);
    ASSERT_TRUE(s.ok());
    id = (*s)->id();
    (*s)->Touch(t);
    ASSERT_TRUE(store.Flush().ok());
  }
  SessionStore store(Options());
  std::vector<std::string> problems;
  ASSERT_TRUE(store.Load(Loader, &problems).ok());
  auto all = store.List();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0]->access_time(), t);
}

}  // namespace
}  // namespace ltlcg::server
