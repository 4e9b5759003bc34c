#include "core/plan/planning_dfa_cache.h"

#include <utility>

#include "core/automaton/build_planning_dfa.h"

namespace ltlcg::plan {

std::size_t PlanningDfaCache::BytesOf(const automaton::PlanningDfa& dfa) {
  std::size_t bytes = sizeof(dfa) + dfa.next.size() * sizeof(automaton::StateId) +
                      dfa.stop_accepts.size() + dfa.sink.size() +
                      dfa.obligations.size() * sizeof(ltl::Formula);
  for (const auto& letter : dfa.letters) {
    bytes += sizeof(letter);
    for (const std::string& name : letter) bytes += sizeof(name) + name.capacity();
  }
  for (const std::string& p : dfa.propositions) bytes += sizeof(p) + p.capacity();
  return bytes;
}

absl::StatusOr<std::shared_ptr<const automaton::PlanningDfa>> PlanningDfaCache::Get(
    const ltl::Formula& formula, const map::LabelMap& labels, const CancelToken& cancel) {
  std::shared_ptr<const automaton::PlanningDfa> hit;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (labels_ == nullptr) labels_ = &labels;
    if (labels_ != &labels) {
      return absl::InvalidArgumentError(
          "this automaton cache holds another map's automata (one cache per prepared map)");
    }
    if (auto it = entries_.find(formula); it != entries_.end()) {
      ++hits_;
      it->second.last_use = ++clock_;
      hit = it->second.dfa;
    } else {
      ++misses_;
    }
  }
  if (observer_) observer_(hit != nullptr);
  if (hit != nullptr) return hit;
  // Built outside the lock: a large automaton must not stall the hits of other plans.
  absl::StatusOr<automaton::PlanningDfa> built =
      automaton::BuildPlanningDfa(formula, labels.LetterNames(), {}, &cancel);
  if (!built.ok()) return built.status();
  auto dfa = std::make_shared<const automaton::PlanningDfa>(*std::move(built));
  const std::size_t size = BytesOf(*dfa);
  if (size > max_bytes_ / 4) return dfa;

  std::lock_guard<std::mutex> lock(mu_);
  if (entries_.contains(formula)) return dfa;  // another caller built it meanwhile
  while (bytes_ + size > max_bytes_ && !entries_.empty()) {
    auto oldest = entries_.begin();
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->second.last_use < oldest->second.last_use) oldest = it;
    }
    bytes_ -= oldest->second.bytes;
    entries_.erase(oldest);
  }
  entries_.emplace(formula, Entry{dfa, size, ++clock_});
  bytes_ += size;
  return dfa;
}

std::int64_t PlanningDfaCache::hits() const {
  std::lock_guard<std::mutex> lock(mu_);
  return hits_;
}
std::int64_t PlanningDfaCache::misses() const {
  std::lock_guard<std::mutex> lock(mu_);
  return misses_;
}
std::size_t PlanningDfaCache::bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return bytes_;
}

}  // namespace ltlcg::plan
