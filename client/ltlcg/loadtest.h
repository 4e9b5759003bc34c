// The pure parts of `ltlcg loadtest` (cmd_loadtest.cc), kept free of gRPC so unit tests and
// the gRPC benchmark (tests/bench/bench_grpc.cc) can use them:
//
//   ParseMix            "plan:70,translate:20,upload:10" -> weights per operation
//   IsLoopbackTarget    is a gRPC target address on this machine (the tool refuses others)
//   Percentile          nearest-rank percentile of latency samples
//   SampleMapJson       a small generated apartment (rooms, doors, furniture) as map JSON
//   SampleFormulas /    plan tasks and instructions that are feasible on every sample map
//   SampleInstructions
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ltlcg::loadtest {

// The operations a load test mixes. kSession is a session flood: CreateSession + UploadMap of
// a fresh sample map, never deleted while the test runs (RESOURCE_EXHAUSTED once the server's
// --max_sessions is reached).
enum class Op { kPlan = 0, kTranslate = 1, kUpload = 2, kSession = 3 };
inline constexpr int kNumOps = 4;
absl::string_view OpName(Op op);   // "plan", "translate", "upload", "session"
absl::string_view RpcName(Op op);  // "Plan", "Translate", "UploadMap", "CreateSession+UploadMap"

// Weights per operation, indexed by Op; at least one is positive.
using Mix = std::array<int, kNumOps>;

// "plan:70,translate:20,upload:10": comma-separated name:weight pairs, weights non-negative
// integers, each name at most once, total > 0. Weights are relative (they need not sum to
// 100). INVALID_ARGUMENT naming the bad part.
absl::StatusOr<Mix> ParseMix(absl::string_view text);

// Picks an operation for a uniform draw u in [0, total weight).
Op PickOp(const Mix& mix, int u);
int TotalWeight(const Mix& mix);

// True when `target` (a gRPC target: "HOST:PORT", "[V6]:PORT", "dns:///HOST:PORT",
// "ipv4:ADDR:PORT", "ipv6:[ADDR]:PORT", "unix:PATH", "unix-abstract:NAME") names this machine:
// localhost, 127.0.0.0/8, ::1 or a Unix socket. No name is resolved (a name other than
// localhost may point anywhere), so "myhost:50051" is refused even if it is this machine.
bool IsLoopbackTarget(absl::string_view target);

// The p-th percentile (0 < p <= 100) of `samples` by the nearest-rank method: the smallest
// sample with at least p % of the samples at or below it. Sorts `samples` in place; 0 when
// empty. O(n log n).
double Percentile(std::vector<double>& samples, double p);

// A generated apartment of 48 x 32 cells at 0.25 m: outer walls, a hallway, four rooms with
// doors (kitchen, living room with sofa and tv, dining room with a table and chairs, bedroom
// with a bed). `variant` shifts the furniture inside its room, so uploads differ from one
// another while every sample formula stays feasible from SampleStart(). Classes, in this
// order, define the propositions chair, table, tv, sofa, kitchen, bed (object_1 .. object_6
// in the translation prompts).
std::string SampleMapJson(std::uint32_t variant);
// A hallway cell (col, row) that is free on every variant.
std::array<int, 2> SampleStart();

// Plan tasks (Spot infix) feasible on every sample map from SampleStart().
const std::vector<std::string>& SampleFormulas();

// Instructions whose translation the load-test fixtures answer
// (tests/data/loadtest_mock_fixtures.jsonl).
const std::vector<std::string>& SampleInstructions();

}  // namespace ltlcg::loadtest
