#include "core/automaton/minimize_dfa.h"

#include <deque>

#include "absl/container/flat_hash_map.h"

namespace ltlcg::automaton {

PlanningDfa MinimizePlanningDfa(const PlanningDfa& dfa) {
  const std::size_t n = static_cast<std::size_t>(dfa.num_states);
  const std::size_t k = dfa.num_letters();

  // Initial partition: by stop-accept vector.
  std::vector<std::int32_t> block(n);
  std::int32_t num_blocks = 0;
  {
    absl::flat_hash_map<std::vector<std::uint8_t>, std::int32_t> ids;
    for (std::size_t q = 0; q < n; ++q) {
      std::vector<std::uint8_t> key(dfa.stop_accepts.begin() + q * k,
                                    dfa.stop_accepts.begin() + (q + 1) * k);
      block[q] =
          ids.try_emplace(std::move(key), static_cast<std::int32_t>(ids.size())).first->second;
    }
    num_blocks = static_cast<std::int32_t>(ids.size());
  }
  // Refinement: a state's signature is its block and its successors' blocks.
  for (;;) {
    absl::flat_hash_map<std::vector<std::int32_t>, std::int32_t> ids;
    std::vector<std::int32_t> refined(n);
    std::vector<std::int32_t> key(k + 1);
    for (std::size_t q = 0; q < n; ++q) {
      key[0] = block[q];
      for (std::size_t a = 0; a < k; ++a) key[a + 1] = block[dfa.next[q * k + a]];
      refined[q] = ids.try_emplace(key, static_cast<std::int32_t>(ids.size())).first->second;
    }
    const auto count = static_cast<std::int32_t>(ids.size());
    block = std::move(refined);
    if (count == num_blocks) break;  // refinement only splits: equal count means stable
    num_blocks = count;
  }

  // Representative of each block: its first member in the input's numbering.
  std::vector<std::int32_t> rep(num_blocks, -1);
  for (std::size_t q = 0; q < n; ++q) {
    if (rep[block[q]] < 0) rep[block[q]] = static_cast<std::int32_t>(q);
  }
  // Canonical numbering: BFS over blocks from the initial block, letters in order.
  std::vector<StateId> number(num_blocks, -1);
  std::vector<std::int32_t> order;
  std::deque<std::int32_t> queue{block[dfa.initial]};
  number[block[dfa.initial]] = 0;
  while (!queue.empty()) {
    std::int32_t b = queue.front();
    queue.pop_front();
    order.push_back(b);
    for (std::size_t a = 0; a < k; ++a) {
      std::int32_t c = block[dfa.next[rep[b] * k + a]];
      if (number[c] < 0) {
        number[c] = static_cast<StateId>(order.size() + queue.size());
        queue.push_back(c);
      }
    }
  }

  PlanningDfa out;
  out.propositions = dfa.propositions;
  out.letters = dfa.letters;
  out.num_states = static_cast<std::int32_t>(order.size());
  out.initial = 0;
  out.next.resize(order.size() * k);
  out.stop_accepts.resize(order.size() * k);
  const bool obligations = !dfa.obligations.empty();
  if (obligations) out.obligations.reserve(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t q = static_cast<std::size_t>(rep[order[i]]);
    for (std::size_t a = 0; a < k; ++a) {
      out.next[i * k + a] = number[block[dfa.next[q * k + a]]];
      out.stop_accepts[i * k + a] = dfa.stop_accepts[q * k + a];
    }
    if (obligations) out.obligations.push_back(dfa.obligations[q]);
  }
  out.sink.assign(order.size(), 0);
  return out;
}

}  // namespace ltlcg::automaton
