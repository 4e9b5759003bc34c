#include "core/automaton/readable_obligations.h"

#include <cstdint>

#include "core/automaton/progression.h"
#include "core/ltl/simplify.h"

namespace ltlcg::automaton {

std::vector<ltl::Formula> ReadableObligations(const ltl::Formula& formula, const PlanningDfa& dfa) {
  const std::size_t n = static_cast<std::size_t>(dfa.num_states);
  std::vector<ltl::Formula> out(n);
  std::vector<std::uint8_t> known(n, 0);
  if (n == 0) return out;
  out[dfa.initial] = formula;
  known[dfa.initial] = 1;
  std::vector<StateId> queue{dfa.initial};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const StateId q = queue[head];
    for (std::size_t a = 0; a < dfa.num_letters(); ++a) {
      const StateId t = dfa.Next(q, static_cast<LetterId>(a));
      if (known[t]) continue;
      known[t] = 1;
      // Simplified: progression leaves subsumed disjuncts behind (F(h & F g) after h is
      // F g | F(h & F g)), which would name done parts of the task as still to do.
      out[t] =
          dfa.IsSink(t) ? ltl::Formula::False() : ltl::Simplify(Progress(out[q], dfa.letters[a]));
      queue.push_back(t);
    }
  }
  // A state no word reaches (a minimised automaton has none) keeps Formula()'s true.
  return out;
}

}  // namespace ltlcg::automaton
