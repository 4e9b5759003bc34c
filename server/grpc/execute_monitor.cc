#include "server/grpc/execute_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "core/automaton/progression.h"
#include "core/ltl/simplify.h"

namespace ltlcg::server {
namespace {

double SegmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

}  // namespace

ExecutionMonitor::ExecutionMonitor(std::shared_ptr<const plan::PreparedMap> map,
                                   ltl::Formula formula, double deviation_threshold)
    : map_(std::move(map)),
      formula_(formula),
      residual_(std::move(formula)),
      threshold_(deviation_threshold > 0 ? deviation_threshold : 2 * map_->grid->resolution()) {}

MonitorStep ExecutionMonitor::Start(map::Cell start, plan::PlanResult plan) {
  return Begin(start, std::move(plan), /*read_start=*/true);
}

MonitorStep ExecutionMonitor::Resume(map::Cell start, plan::PlanResult plan) {
  return Begin(start, std::move(plan), /*read_start=*/false);
}

MonitorStep ExecutionMonitor::Begin(map::Cell start, plan::PlanResult plan, bool read_start) {
  cell_ = start;
  label_ = map_->labels.cell_label[map_->grid->Index(start)];
  SetPlan(std::move(plan));
  if (plan_.states.empty()) state_ = read_start ? dfa_->Next(dfa_->initial, label_) : dfa_->initial;
  if (read_start) Read(label_);
  MonitorStep step;
  step.cell = cell_;
  step.state = state_;
  step.accepting = dfa_->StopAccepts(state_, label_);
  step.kind = step.accepting ? MonitorStep::Kind::kDone : MonitorStep::Kind::kProgress;
  return step;
}

void ExecutionMonitor::SetPlan(plan::PlanResult plan) {
  plan_ = std::move(plan);
  dfa_ = plan_.dfa;
  path_index_ = 0;
  // A plan from the current cell starts in the state after that cell (its states[0]); after a
  // map change this moves the task into the new automaton.
  if (!plan_.states.empty()) state_ = plan_.states.front();
}

void ExecutionMonitor::ChangeMap(std::shared_ptr<const plan::PreparedMap> map) {
  formula_ = residual_;
  map_ = std::move(map);
  label_ = map_->grid->InBounds(cell_) ? map_->labels.cell_label[map_->grid->Index(cell_)] : 0;
}

std::vector<std::string> ExecutionMonitor::label() const {
  std::vector<std::string> out;
  for (auto p : map_->labels.label_sets[label_]) out.push_back(map_->labels.propositions[p]);
  return out;
}

void ExecutionMonitor::Read(std::uint32_t label) {
  std::vector<std::string> letter;
  for (auto p : map_->labels.label_sets[label]) letter.push_back(map_->labels.propositions[p]);
  residual_ = ltl::Simplify(automaton::Progress(residual_, letter));
  const auto task_props = formula_.Propositions();
  for (const std::string& name : letter) {
    if (std::find(task_props.begin(), task_props.end(), name) != task_props.end() &&
        std::find(visited_.begin(), visited_.end(), name) == visited_.end()) {
      visited_.push_back(name);
    }
  }
}

double ExecutionMonitor::DistanceToPath(double x, double y) const {
  const auto& cells = plan_.cells;
  const map::SemanticGrid& g = *map_->grid;
  if (cells.empty()) return 0;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t from = path_index_ > 0 ? path_index_ - 1 : 0;
  if (from + 1 >= cells.size()) {
    const auto& c = cells.back();
    return std::hypot(x - g.CenterX(c), y - g.CenterY(c));
  }
  for (std::size_t i = from; i + 1 < cells.size(); ++i) {
    best = std::min(best, SegmentDistance(x, y, g.CenterX(cells[i]), g.CenterY(cells[i]),
                                          g.CenterX(cells[i + 1]), g.CenterY(cells[i + 1])));
  }
  return best;
}

absl::StatusOr<MonitorStep> ExecutionMonitor::Observe(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    return absl::InvalidArgumentError("odometry must be finite");
  }
  auto cell = map_->grid->CellAt(x, y);
  if (!cell) {
    return absl::InvalidArgumentError(absl::StrCat("pose (", x, ", ", y, ") is outside the map"));
  }
  MonitorStep step;
  step.cell = *cell;
  if (*cell == cell_) {
    step.state = state_;
    step.accepting = dfa_->StopAccepts(state_, label_);
    step.deviation = DistanceToPath(x, y);
    return step;
  }
  cell_ = *cell;
  label_ = map_->labels.cell_label[map_->grid->Index(cell_)];
  state_ = dfa_->Next(state_, static_cast<automaton::LetterId>(label_));
  const ltl::Formula left_before = residual_;
  Read(label_);
  step.state = state_;
  step.accepting = dfa_->StopAccepts(state_, label_);
  if (dfa_->IsSink(state_)) {
    step.kind = MonitorStep::Kind::kViolated;
    step.violation = absl::StrFormat(
        "entering cell (%d, %d) labelled {%s} violates the task: what was left, %s, can no "
        "longer be satisfied",
        cell_.col, cell_.row, absl::StrJoin(label(), ", "), left_before.ToString());
    return step;
  }
  if (step.accepting) {
    step.kind = MonitorStep::Kind::kDone;
    return step;
  }
  step.kind = MonitorStep::Kind::kProgress;
  // Where on the plan is the robot? Search forward (the robot may skip cells between poses).
  for (std::size_t j = path_index_; j < plan_.cells.size(); ++j) {
    if (plan_.cells[j] == cell_) {
      path_index_ = static_cast<int>(j);
      if (j < plan_.states.size() && plan_.states[j] != state_) {
        step.replan_reason = "the task state left the plan's (an unplanned label was read)";
      }
      break;
    }
  }
  step.deviation = DistanceToPath(x, y);
  if (!step.replan_reason && step.deviation > threshold_) {
    step.replan_reason =
        absl::StrFormat("deviation %.2f m > %.2f m from the path", step.deviation, threshold_);
  }
  return step;
}

}  // namespace ltlcg::server
