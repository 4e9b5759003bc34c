#include "core/automaton/accepts_over.h"

#include <cstdint>
#include <vector>

namespace ltlcg::automaton {

bool AcceptsOver(const PlanningDfa& dfa, StateId from, absl::FunctionRef<bool(LetterId)> allowed) {
  std::vector<std::uint8_t> seen(dfa.num_states, 0);
  std::vector<StateId> todo = {from};
  seen[from] = 1;
  while (!todo.empty()) {
    const StateId q = todo.back();
    todo.pop_back();
    for (std::size_t a = 0; a < dfa.num_letters(); ++a) {
      const auto letter = static_cast<LetterId>(a);
      if (!allowed(letter)) continue;
      const StateId q2 = dfa.Next(q, letter);
      if (dfa.StopAccepts(q2, letter)) return true;
      if (!seen[q2] && !dfa.IsSink(q2)) {
        seen[q2] = 1;
        todo.push_back(q2);
      }
    }
  }
  return false;
}

bool CanStillAccept(const PlanningDfa& dfa, StateId q, LetterId last,
                    absl::FunctionRef<bool(LetterId)> allowed) {
  return dfa.StopAccepts(q, last) || AcceptsOver(dfa, q, allowed);
}

}  // namespace ltlcg::automaton
