#include "core/plan/diagnosis.h"

#include <algorithm>

#include "absl/container/flat_hash_set.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/automaton/accepts_over.h"
#include "core/automaton/build_planning_dfa.h"
#include "core/automaton/readable_obligations.h"
#include "core/plan/safe_components.h"

namespace ltlcg::plan {
namespace {

std::string Quoted(const std::vector<std::string>& names) {
  std::vector<std::string> q;
  for (const auto& n : names) q.push_back(absl::StrCat("'", n, "'"));
  return absl::StrJoin(q, ", ");
}

std::string LabelText(const map::LabelMap& labels, std::uint32_t label) {
  std::vector<std::string> names;
  for (std::uint32_t p : labels.label_sets[label]) names.push_back(labels.propositions[p]);
  return names.empty() ? "{}" : absl::StrCat("{", absl::StrJoin(names, ", "), "}");
}

// True iff every first letter leads to a sink: no word over the automaton's letters is accepted.
bool NothingAccepted(const automaton::PlanningDfa& dfa) {
  for (std::size_t a = 0; a < dfa.num_letters(); ++a) {
    if (!dfa.IsSink(dfa.Next(dfa.initial, static_cast<automaton::LetterId>(a)))) return false;
  }
  return true;
}

}  // namespace

std::string DiagnoseInfeasible(const DiagnosisInput& in, const CancelToken& cancel) {
  const map::LabelMap& labels = *in.labels;
  const GridGraph& graph = *in.graph;
  std::vector<std::string> findings;

  // Which propositions occur anywhere, and on safe cells reachable from the start.
  const std::size_t num_props = labels.propositions.size();
  std::vector<std::uint8_t> on_map(num_props, 0), reachable(num_props, 0);
  std::vector<std::uint8_t> label_seen(labels.label_sets.size(), 0),
      label_reached(labels.label_sets.size(), 0);
  for (std::uint32_t l : labels.cell_label) label_seen[l] = 1;
  const bool start_ok = graph.InBounds(in.start) && graph.Safe(graph.Pad(in.start));
  if (start_ok) {
    label_reached = in.reachable_labels != nullptr
                        ? *in.reachable_labels
                        : ComputeSafeComponents(graph, labels.cell_label)
                              .LabelsReachableFrom(graph.Pad(in.start), labels.label_sets.size());
    label_reached.resize(labels.label_sets.size(), 0);
  }
  for (std::size_t l = 0; l < labels.label_sets.size(); ++l) {
    for (std::uint32_t p : labels.label_sets[l]) {
      on_map[p] |= label_seen[l];
      reachable[p] |= label_reached[l];
    }
  }
  // A proposition is blamed only if the task needs it: every accepted continuation from the
  // start reads it, even if every other label set of the map were reachable. With nothing
  // accepted over the map's label sets at all (a proposition missing, or never together with
  // another), the test is asked of the formula over all its letters instead; an unsatisfiable
  // formula needs nothing in particular (it is reported as such below).
  absl::StatusOr<automaton::PlanningDfa> full =
      automaton::BuildPlanningDfaFullAlphabet(*in.formula, {}, &cancel);
  const bool unsatisfiable = full.ok() && NothingAccepted(*full);
  const bool map_accepts =
      in.dfa != nullptr &&
      automaton::AcceptsOver(*in.dfa, in.start_state, [](automaton::LetterId) { return true; });
  auto needed = [&](const std::string& ap) {
    if (unsatisfiable) return false;
    if (map_accepts) {
      return !automaton::AcceptsOver(*in.dfa, in.start_state, [&](automaton::LetterId a) {
        const auto& letter = in.dfa->letters[a];
        return std::find(letter.begin(), letter.end(), ap) == letter.end();
      });
    }
    if (!full.ok()) return true;  // too many propositions to tell: keep the finding
    const auto it = std::find(full->propositions.begin(), full->propositions.end(), ap);
    if (it == full->propositions.end()) return false;
    const auto bit = static_cast<std::size_t>(it - full->propositions.begin());
    return !automaton::AcceptsOver(*full, full->initial, [&](automaton::LetterId a) {
      return ((static_cast<std::size_t>(a) >> bit) & 1) == 0;
    });
  };
  std::vector<std::string> missing, unreachable;
  for (const std::string& ap : in.formula->Propositions()) {
    const auto it = std::find(labels.propositions.begin(), labels.propositions.end(), ap);
    const std::size_t p = static_cast<std::size_t>(it - labels.propositions.begin());
    if (it == labels.propositions.end() || !on_map[p]) {
      if (needed(ap)) missing.push_back(ap);
    } else if (start_ok && !reachable[p] && needed(ap)) {
      unreachable.push_back(ap);
    }
  }
  // Alternatives: no single proposition is needed, yet the reachable label sets cannot do the
  // task; name the unreachable propositions each of which would complete it.
  const bool reachable_accepts =
      !start_ok || !map_accepts ||
      automaton::AcceptsOver(*in.dfa, in.start_state,
                             [&](automaton::LetterId a) { return label_reached[a] != 0; });
  std::vector<std::string> alternatives;
  if (!reachable_accepts && missing.empty() && unreachable.empty()) {
    for (const std::string& ap : in.formula->Propositions()) {
      const auto it = std::find(labels.propositions.begin(), labels.propositions.end(), ap);
      const std::size_t p = static_cast<std::size_t>(it - labels.propositions.begin());
      if (it == labels.propositions.end() || reachable[p]) continue;
      const bool completes =
          automaton::AcceptsOver(*in.dfa, in.start_state, [&](automaton::LetterId a) {
            const auto& set = labels.label_sets[a];
            return label_reached[a] != 0 ||
                   std::find(set.begin(), set.end(), static_cast<std::uint32_t>(p)) != set.end();
          });
      if (completes) alternatives.push_back(ap);
    }
  }
  if (!alternatives.empty()) {
    findings.push_back(absl::StrCat("the task needs ", alternatives.size() == 1 ? "" : "one of ",
                                    Quoted(alternatives), ", on the map but on no safe cell ",
                                    "reachable from the start (", in.start.col, ",", in.start.row,
                                    ")"));
  }
  // No single unreachable proposition completes the task either: it needs label sets (some
  // propositions together) that occur only out of reach.
  const bool combination_unreachable =
      !reachable_accepts && missing.empty() && unreachable.empty() && alternatives.empty();
  if (combination_unreachable) {
    findings.push_back(absl::StrCat("no sequence of the label sets on safe cells reachable from ",
                                    "the start (", in.start.col, ",", in.start.row, ") satisfies ",
                                    in.formula->ToString(),
                                    ": the label sets it needs occur only out of reach"));
  }
  if (!missing.empty()) {
    findings.push_back(
        absl::StrCat("the formula needs ", Quoted(missing),
                     " but the map has no cell labelled so (map propositions: ",
                     labels.propositions.empty() ? "none" : Quoted(labels.propositions), ")"));
  }
  if (!unreachable.empty()) {
    findings.push_back(absl::StrCat(Quoted(unreachable), unreachable.size() == 1 ? " is" : " are",
                                    " on the map but on no safe cell reachable from the start (",
                                    in.start.col, ",", in.start.row, ")"));
  }
  if (!start_ok) {
    findings.push_back(absl::StrCat("the start cell (", in.start.col, ",", in.start.row,
                                    ") is not safe (an obstacle or within the safety margin)"));
  }

  // The formula itself.
  bool formula_blamed = false;
  if (unsatisfiable) {
    findings.push_back(absl::StrCat("the formula ", in.formula->ToString(),
                                    " is unsatisfiable: no path, on any map, satisfies it"));
    formula_blamed = true;
  } else if (in.dfa != nullptr && NothingAccepted(*in.dfa)) {
    // With propositions missing that is the explanation already; otherwise the map's label
    // sets cannot be combined into an accepted word.
    if (missing.empty()) {
      findings.push_back(absl::StrCat("no sequence of the label sets this map has satisfies ",
                                      in.formula->ToString(),
                                      " (propositions it needs together never occur together)"));
    }
    formula_blamed = true;
  }

  // The start.
  if (!formula_blamed && start_ok && in.dfa != nullptr && in.dfa->IsSink(in.start_state)) {
    const std::uint32_t l =
        labels.cell_label[static_cast<std::size_t>(in.start.row) * graph.width() + in.start.col];
    if (in.start_state_given) {
      findings.push_back(absl::StrCat("the given start state ", in.start_state,
                                      " can no longer satisfy the task"));
    } else {
      findings.push_back(absl::StrCat("the start cell (", in.start.col, ",", in.start.row,
                                      ") with label ", LabelText(labels, l), " already violates ",
                                      in.formula->ToString()));
    }
    formula_blamed = true;
  }

  if (findings.empty() || (!formula_blamed && missing.empty() && unreachable.empty() &&
                           alternatives.empty() && !combination_unreachable && start_ok)) {
    std::vector<std::string> obligations;
    if (in.reached != nullptr && in.dfa != nullptr) {
      // The planners' automata carry no obligations (planning_dfa.h): worded here, once.
      const std::vector<ltl::Formula> worded =
          in.dfa->obligations.empty() ? automaton::ReadableObligations(*in.formula, *in.dfa)
                                      : in.dfa->obligations;
      for (std::size_t q = 0; q < in.reached->size() && obligations.size() < 4; ++q) {
        if ((*in.reached)[q] && !in.dfa->IsSink(static_cast<automaton::StateId>(q)) &&
            q < worded.size()) {
          obligations.push_back(worded[q].ToString());
        }
      }
    }
    std::string text =
        absl::StrCat("every safe path from the start (", in.start.col, ",", in.start.row,
                     ") is blocked by a constraint of ", in.formula->ToString(),
                     " (e.g. an avoided region or an ordering that cannot be kept on this map)");
    if (!obligations.empty()) {
      absl::StrAppend(&text,
                      "; obligations the search reached: ", absl::StrJoin(obligations, " | "));
    }
    findings.push_back(text);
  }
  return absl::StrJoin(findings, "; ");
}

}  // namespace ltlcg::plan
