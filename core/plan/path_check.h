// Independent check of a plan, written without the planner's data structures so that tests
// (and callers that receive plans from elsewhere) can trust it: every cell inside the map and
// safe, every step a legal move (adjacent; diagonal only under 8-connectivity and with both
// orthogonal neighbours safe), the word l(x_1)..l(x_T) accepted under the stutter-extended
// semantics by direct LTL evaluation (ltl::EvaluateOnStutteredWord, not the automaton), and
// the claimed cost equal to the recomputed one.
// Complexity: O(T) plus the evaluation of the formula on the word.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/ltl/formula.h"
#include "core/map/semantic_grid.h"
#include "core/plan/grid_graph.h"

namespace ltlcg::plan {

struct PathCheckInput {
  std::int32_t width = 0, height = 0;
  double resolution = 1;
  std::span<const std::uint8_t> safe;          // row-major
  std::span<const std::uint32_t> cell_letter;  // row-major, index into letters
  const std::vector<std::vector<std::string>>* letters = nullptr;
  Connectivity connectivity = Connectivity::k8;
};

// Cost of the path in metres (resolution x (straight + sqrt2 x diagonal moves)), or
// INVALID_ARGUMENT describing the first illegal cell or move.
absl::StatusOr<double> RecomputeCost(const PathCheckInput& in, const std::vector<map::Cell>& cells);

// OK iff the path is legal, accepted, and costs `claimed_cost` (within 1e-9 relative).
absl::Status CheckPlan(const PathCheckInput& in, const ltl::Formula& formula,
                       const std::vector<map::Cell>& cells, double claimed_cost);

}  // namespace ltlcg::plan
