#include "core/automaton/dfa_io.h"

#include <map>
#include <set>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/ltl/printer.h"
#include "nlohmann/json.hpp"

namespace ltlcg::automaton {
namespace {

// Escapes `"` and `\` (and newlines, as DOT's `\n`) for double-quoted DOT and HOA strings.
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string LetterText(const std::vector<std::string>& letter) {
  return absl::StrCat("{", absl::StrJoin(letter, ","), "}");
}

// Obligations are optional (planning_dfa.h); they are printed when there is one per state.
bool HasObligations(const PlanningDfa& dfa) {
  return dfa.obligations.size() == static_cast<std::size_t>(dfa.num_states);
}

}  // namespace

std::string DfaToJson(const PlanningDfa& dfa) {
  const std::size_t k = dfa.num_letters();
  nlohmann::json j;
  j["propositions"] = dfa.propositions;
  j["letters"] = dfa.letters;
  j["num_states"] = dfa.num_states;
  nlohmann::json states = nlohmann::json::array(), next = nlohmann::json::array(),
                 stop = nlohmann::json::array(), sink = nlohmann::json::array(),
                 obligations = nlohmann::json::array();
  for (StateId q = 0; q < dfa.num_states; ++q) {
    states.push_back(q);
    nlohmann::json row = nlohmann::json::array(), stop_row = nlohmann::json::array();
    for (std::size_t a = 0; a < k; ++a) {
      row.push_back(dfa.Next(q, static_cast<LetterId>(a)));
      stop_row.push_back(dfa.StopAccepts(q, static_cast<LetterId>(a)));
    }
    next.push_back(std::move(row));
    stop.push_back(std::move(stop_row));
    sink.push_back(static_cast<bool>(dfa.IsSink(q)));
    if (HasObligations(dfa)) obligations.push_back(ltl::ToSpot(dfa.obligations[q]));
  }
  j["states"] = std::move(states);
  j["initial"] = dfa.initial;
  j["transitions"] = std::move(next);
  j["stop_accepts"] = std::move(stop);
  j["sink"] = std::move(sink);
  if (HasObligations(dfa)) j["obligations"] = std::move(obligations);
  return j.dump();
}

std::string DfaToDot(const PlanningDfa& dfa) {
  const std::size_t k = dfa.num_letters();
  std::string out = "digraph planning_dfa {\n  rankdir=LR;\n  node [shape=box, style=rounded];\n";
  absl::StrAppend(&out, "  init [shape=point];\n  init -> ", dfa.initial, ";\n");
  for (StateId q = 0; q < dfa.num_states; ++q) {
    const std::string label = HasObligations(dfa)
                                  ? absl::StrCat(q, "\n", ltl::ToSpot(dfa.obligations[q]))
                                  : absl::StrCat(q);
    absl::StrAppend(&out, "  ", q, " [label=", Quote(label),
                    dfa.IsSink(q) ? ", style=\"rounded,dashed\"" : "", "];\n");
  }
  for (StateId q = 0; q < dfa.num_states; ++q) {
    // (target, stop accepted) -> letters, so parallel edges are drawn once.
    std::map<std::pair<StateId, bool>, std::vector<std::string>> groups;
    for (std::size_t a = 0; a < k; ++a) {
      const StateId t = dfa.Next(q, static_cast<LetterId>(a));
      groups[{t, dfa.StopAccepts(t, static_cast<LetterId>(a)) != 0}].push_back(
          LetterText(dfa.letters[a]));
    }
    for (const auto& [key, letters] : groups) {
      absl::StrAppend(&out, "  ", q, " -> ", key.first,
                      " [label=", Quote(absl::StrJoin(letters, " ")),
                      key.second ? ", style=bold, color=darkgreen" : "", "];\n");
    }
  }
  out += "}\n";
  return out;
}

std::string DfaToHoa(const PlanningDfa& dfa, const std::string& name) {
  const std::size_t k = dfa.num_letters();
  const std::size_t m = dfa.propositions.size();
  absl::flat_hash_map<std::string, std::size_t> prop_index;
  for (std::size_t i = 0; i < m; ++i) prop_index.emplace(dfa.propositions[i], i);
  // Guard of each letter: the full minterm of its projection onto the propositions.
  std::vector<std::string> guards(k);
  std::set<std::string> distinct;
  for (std::size_t a = 0; a < k; ++a) {
    std::vector<bool> holds(m, false);
    for (const std::string& p : dfa.letters[a]) {
      if (auto it = prop_index.find(p); it != prop_index.end()) holds[it->second] = true;
    }
    std::vector<std::string> lits;
    for (std::size_t i = 0; i < m; ++i) lits.push_back(absl::StrCat(holds[i] ? "" : "!", i));
    guards[a] = m == 0 ? "t" : absl::StrJoin(lits, "&");
    distinct.insert(guards[a]);
  }
  const bool complete = m < 63 && distinct.size() == (std::size_t{1} << m);

  std::string out = "HOA: v1\n";
  if (!name.empty()) absl::StrAppend(&out, "name: ", Quote(name), "\n");
  absl::StrAppend(&out, "States: ", dfa.num_states, "\nStart: ", dfa.initial, "\nAP: ", m);
  for (const std::string& p : dfa.propositions) absl::StrAppend(&out, " ", Quote(p));
  absl::StrAppend(&out,
                  "\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n"
                  "properties: trans-labels explicit-labels trans-acc deterministic",
                  complete ? " complete" : "", "\n",
                  "/* ltlcg planning automaton: mark {0} on an edge = stopping right after it "
                  "is accepted (exact on stutter-ended words) */\n--BODY--\n");
  for (StateId q = 0; q < dfa.num_states; ++q) {
    absl::StrAppend(&out, "State: ", q);
    if (HasObligations(dfa)) absl::StrAppend(&out, " ", Quote(ltl::ToSpot(dfa.obligations[q])));
    absl::StrAppend(&out, "\n");
    std::set<std::string> written;
    for (std::size_t a = 0; a < k; ++a) {
      if (!written.insert(guards[a]).second) continue;  // same projection: same edge
      const StateId t = dfa.Next(q, static_cast<LetterId>(a));
      absl::StrAppend(&out, "[", guards[a], "] ", t,
                      dfa.StopAccepts(t, static_cast<LetterId>(a)) ? " {0}" : "", "\n");
    }
  }
  out += "--END--\n";
  return out;
}

}  // namespace ltlcg::automaton
