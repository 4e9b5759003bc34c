#include "core/automaton/sink_states.h"

namespace ltlcg::automaton {

std::vector<std::uint8_t> ComputeSinkStates(const PlanningDfa& dfa) {
  const std::size_t n = static_cast<std::size_t>(dfa.num_states);
  const std::size_t k = dfa.num_letters();
  // Reverse edges in CSR form: preds of q are rev[start[q] .. start[q+1]).
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t i = 0; i < n * k; ++i) ++start[dfa.next[i] + 1];
  for (std::size_t q = 0; q < n; ++q) start[q + 1] += start[q];
  std::vector<StateId> rev(n * k);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t q = 0; q < n; ++q) {
    for (std::size_t a = 0; a < k; ++a) rev[fill[dfa.next[q * k + a]]++] = static_cast<StateId>(q);
  }

  std::vector<std::uint8_t> live(n, 0);
  std::vector<StateId> stack;
  for (std::size_t q = 0; q < n; ++q) {
    for (std::size_t a = 0; a < k; ++a) {
      if (dfa.StopAccepts(dfa.next[q * k + a], static_cast<LetterId>(a))) {
        live[q] = 1;
        stack.push_back(static_cast<StateId>(q));
        break;
      }
    }
  }
  while (!stack.empty()) {
    StateId q = stack.back();
    stack.pop_back();
    for (std::size_t i = start[q]; i < start[q + 1]; ++i) {
      if (!live[rev[i]]) {
        live[rev[i]] = 1;
        stack.push_back(rev[i]);
      }
    }
  }
  std::vector<std::uint8_t> sink(n);
  for (std::size_t q = 0; q < n; ++q) sink[q] = !live[q];
  return sink;
}

}  // namespace ltlcg::automaton
