// Planning automata of one map, by formula. A map session plans the same few formulas again and
// again (a robot's standing tasks, Execute's replans), and building the automaton is 7 to 13 %
// of a small plan (bench_grpc's 48 x 32 and 100 x 100 maps, callgrind), all of it repeated
// work: the automaton depends only on the formula and the map's letters (its distinct label
// sets, map/label_map.h).
//
// One cache per PreparedMap: the automata are built over that map's letters, and a map that
// changes comes with a new cache. Thread-safe; cached automata are immutable and shared, so a
// plan keeps its automaton after the cache dropped it. Bounded in bytes (least recently used
// out first; an automaton above a quarter of the budget is built but not kept). Two callers
// missing the same formula at once both build it; one copy stays.
//
// Cost: a hit is one hash of the formula (precomputed: O(1)) under a mutex; a miss is
// BuildPlanningDfa plus O(entries) to evict. An optional observer hears of every lookup (hit
// or miss), outside the mutex: how a service counts them without this class knowing metrics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "core/automaton/planning_dfa.h"
#include "core/ltl/formula.h"
#include "core/map/label_map.h"
#include "core/util/cancel.h"

namespace ltlcg::plan {

class PlanningDfaCache {
 public:
  static constexpr std::size_t kDefaultMaxBytes = std::size_t{8} << 20;
  // Called with true for a hit and false for a miss, once per lookup that got that far (not
  // for a foreign LabelMap); may be called from several threads at once.
  using LookupObserver = std::function<void(bool hit)>;
  explicit PlanningDfaCache(std::size_t max_bytes = kDefaultMaxBytes, LookupObserver observer = {})
      : max_bytes_(max_bytes), observer_(std::move(observer)) {}

  // The planning automaton of `formula` over `labels`' letters (BuildPlanningDfa with default
  // limits); its errors are returned and not cached. Every call must pass the same LabelMap
  // (object, not just value: one PreparedMap's); another is INVALID_ARGUMENT.
  absl::StatusOr<std::shared_ptr<const automaton::PlanningDfa>> Get(const ltl::Formula& formula,
                                                                    const map::LabelMap& labels,
                                                                    const CancelToken& cancel = {});

  std::int64_t hits() const;
  std::int64_t misses() const;
  std::size_t bytes() const;

  // Approximate heap bytes of an automaton (its tables, letters and obligations).
  static std::size_t BytesOf(const automaton::PlanningDfa& dfa);

 private:
  struct Entry {
    std::shared_ptr<const automaton::PlanningDfa> dfa;
    std::size_t bytes = 0;
    std::uint64_t last_use = 0;
  };

  const std::size_t max_bytes_;
  const LookupObserver observer_;
  mutable std::mutex mu_;
  const map::LabelMap* labels_ = nullptr;             // the map's, set by the first call
  absl::flat_hash_map<ltl::Formula, Entry> entries_;  // guarded by mu_
  std::size_t bytes_ = 0;
  std::uint64_t clock_ = 0;
  std::int64_t hits_ = 0, misses_ = 0;
};

}  // namespace ltlcg::plan
