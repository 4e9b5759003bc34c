#include "core/plan/letter_classes.h"

#include <map>

namespace ltlcg::plan {

LetterClasses GroupLetters(const automaton::PlanningDfa& dfa) {
  const std::int32_t num_letters = static_cast<std::int32_t>(dfa.num_letters());
  LetterClasses out;
  out.num_states = dfa.num_states;
  out.class_of_letter.assign(num_letters, 0);
  // A column as a key: (next, stop) for every state. std::map keeps class ids in first-letter
  // order, so class 0 is the class of letter 0 (the empty label set of a map).
  std::map<std::vector<std::int64_t>, std::int32_t> ids;
  std::vector<std::int64_t> column(dfa.num_states);
  for (std::int32_t a = 0; a < num_letters; ++a) {
    for (StateId q = 0; q < dfa.num_states; ++q) {
      column[q] = static_cast<std::int64_t>(dfa.Next(q, a)) * 2 + (dfa.StopAccepts(q, a) ? 1 : 0);
    }
    auto [it, inserted] = ids.emplace(column, out.num_classes);
    if (inserted) {
      out.representative.push_back(a);
      ++out.num_classes;
    }
    out.class_of_letter[a] = it->second;
  }
  const std::int32_t k = out.num_classes;
  out.next.resize(static_cast<std::size_t>(dfa.num_states) * k);
  out.stop.resize(out.next.size());
  for (StateId q = 0; q < dfa.num_states; ++q) {
    for (std::int32_t c = 0; c < k; ++c) {
      out.next[q * k + c] = dfa.Next(q, out.representative[c]);
      out.stop[q * k + c] = dfa.StopAccepts(q, out.representative[c]) ? 1 : 0;
    }
  }
  out.sink.assign(dfa.sink.begin(), dfa.sink.end());
  return out;
}

}  // namespace ltlcg::plan
