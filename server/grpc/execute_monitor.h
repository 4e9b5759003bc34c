// Execution monitoring (no gRPC): follows a robot's poses through the map and the task's
// planning automaton. Each pose maps to a cell; entering a new cell reads its label, advances
// the automaton and classifies the step: progress, constraint violated (a sink state: no
// continuation can satisfy the task any more), or done (stopping here satisfies the task). It
// also says when to replan: the robot is farther than the threshold from the remaining path,
// or the automaton state differs from the one the plan expected at this cell (the robot's
// word left the plan's word).
//
// What is left of the task is tracked twice, for two purposes. The automaton state (of the
// current plan's DFA) drives the verdicts and same-map replans (PlanRequest::start_state). The
// residual obligation, the task formula progressed along every label read so far and
// simplified, is exact in LTL on any map; it is what remaining() reports and what a map change
// re-anchors the task on. A DFA state's own obligation cannot serve there: the DFA is minimised
// over the current map's letters only, so a merged state's obligation is one member's and may
// differ, on another map, from what this robot actually has left.
//
// The automaton reads only the cells the robot is observed in: a robot that crosses a cell
// between two poses does not read it. Poses should come at least once per cell.
// Cost per pose: O(1) for the label and the automaton, O(remaining path) for the deviation.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/automaton/planning_dfa.h"
#include "core/ltl/formula.h"
#include "core/map/semantic_grid.h"
#include "core/plan/task_planner.h"

namespace ltlcg::server {

struct MonitorStep {
  enum class Kind { kSameCell, kProgress, kViolated, kDone };
  Kind kind = Kind::kSameCell;
  map::Cell cell;
  automaton::StateId state = 0;
  bool accepting = false;
  double deviation = 0;  // metres from the remaining path
  // Set when the caller should replan from the current cell and state.
  std::optional<std::string> replan_reason;
  // For kViolated: what was violated, in words.
  std::string violation;
};

class ExecutionMonitor {
 public:
  // deviation_threshold <= 0: 2 x the map resolution.
  ExecutionMonitor(std::shared_ptr<const plan::PreparedMap> map, ltl::Formula formula,
                   double deviation_threshold);

  // The robot is at `start`; `plan` (from PlanTask with start = `start`) becomes the path to
  // follow and its automaton the one to run. states[0] is the state after the start cell.
  // Returns the step at the start (kDone when the task is already satisfied there).
  MonitorStep Start(map::Cell start, plan::PlanResult plan);
  // As Start, for a task resumed at `start` (ExecuteStart.resume): the formula is an obligation
  // that already counts start's label as read, so the label is not read again and `plan` (from
  // PlanTask with start_state = its automaton's initial state) starts in that initial state.
  MonitorStep Resume(map::Cell start, plan::PlanResult plan);
  // A new plan from the current cell (after a replan).
  void SetPlan(plan::PlanResult plan);
  // A new map: the task continues with the residual obligation as its formula, so the caller
  // replans with formula() and start_state = the initial state of its automaton on the new
  // map's letters (the obligation before the next cell is read), then calls SetPlan.
  void ChangeMap(std::shared_ptr<const plan::PreparedMap> map);

  // One pose. INVALID_ARGUMENT when it lies outside the map or is not finite.
  absl::StatusOr<MonitorStep> Observe(double x, double y);

  const ltl::Formula& formula() const { return formula_; }
  automaton::StateId state() const { return state_; }
  map::Cell cell() const { return cell_; }
  // What is left to do: the residual obligation ("true" once the task is done).
  const ltl::Formula& remaining() const { return residual_; }
  // Propositions at the current cell.
  std::vector<std::string> label() const;
  // Propositions of the task seen so far, in visit order.
  const std::vector<std::string>& visited() const { return visited_; }
  int path_index() const { return path_index_; }
  const plan::PlanResult& plan() const { return plan_; }
  const plan::PreparedMap& map() const { return *map_; }
  double threshold() const { return threshold_; }

 private:
  MonitorStep Begin(map::Cell start, plan::PlanResult plan, bool read_start);
  // Reads `label` (the cell just entered): residual and visited propositions.
  void Read(std::uint32_t label);
  double DistanceToPath(double x, double y) const;

  std::shared_ptr<const plan::PreparedMap> map_;
  ltl::Formula formula_;
  ltl::Formula residual_;
  double threshold_;
  plan::PlanResult plan_;
  std::shared_ptr<const automaton::PlanningDfa> dfa_;
  automaton::StateId state_ = 0;
  map::Cell cell_;
  std::uint32_t label_ = 0;
  int path_index_ = 0;
  std::vector<std::string> visited_;
};

}  // namespace ltlcg::server
