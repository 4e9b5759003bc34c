#include "core/plan/path_check.h"

#include <cmath>
#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "core/ltl/lasso_eval.h"

namespace ltlcg::plan {
namespace {

bool SafeAt(const PathCheckInput& in, std::int32_t col, std::int32_t row) {
  if (col < 0 || row < 0 || col >= in.width || row >= in.height) return false;
  return in.safe[static_cast<std::size_t>(row) * in.width + col] != 0;
}

std::string CellText(const map::Cell& c) { return absl::StrCat("(", c.col, ",", c.row, ")"); }

}  // namespace

absl::StatusOr<double> RecomputeCost(const PathCheckInput& in,
                                     const std::vector<map::Cell>& cells) {
  if (cells.empty()) return absl::InvalidArgumentError("path is empty");
  std::int64_t straight = 0, diagonal = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const map::Cell& c = cells[i];
    if (!SafeAt(in, c.col, c.row)) {
      return absl::InvalidArgumentError(
          absl::StrCat("cell ", i, " ", CellText(c), " is outside the map or not safe"));
    }
    if (i == 0) continue;
    const map::Cell& p = cells[i - 1];
    const int dx = c.col - p.col, dy = c.row - p.row;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) {
      return absl::InvalidArgumentError(
          absl::StrCat("step ", i, " ", CellText(p), " -> ", CellText(c), " is not a move"));
    }
    if (dx != 0 && dy != 0) {
      if (in.connectivity == Connectivity::k4) {
        return absl::InvalidArgumentError(
            absl::StrCat("step ", i, " is diagonal under 4-connectivity"));
      }
      if (!SafeAt(in, p.col + dx, p.row) || !SafeAt(in, p.col, p.row + dy)) {
        return absl::InvalidArgumentError(
            absl::StrCat("step ", i, " ", CellText(p), " -> ", CellText(c), " cuts a corner"));
      }
      ++diagonal;
    } else {
      ++straight;
    }
  }
  return in.resolution * (static_cast<double>(straight) + static_cast<double>(diagonal) * kSqrt2);
}

absl::Status CheckPlan(const PathCheckInput& in, const ltl::Formula& formula,
                       const std::vector<map::Cell>& cells, double claimed_cost) {
  absl::StatusOr<double> cost = RecomputeCost(in, cells);
  if (!cost.ok()) return cost.status();
  if (std::abs(*cost - claimed_cost) > 1e-9 * std::max(1.0, std::abs(*cost))) {
    return absl::InvalidArgumentError(
        absl::StrCat("claimed cost ", claimed_cost, " but the path costs ", *cost));
  }
  std::vector<ltl::Letter> word;
  word.reserve(cells.size());
  for (const map::Cell& c : cells) {
    word.push_back(
        (*in.letters)[in.cell_letter[static_cast<std::size_t>(c.row) * in.width + c.col]]);
  }
  if (!ltl::EvaluateOnStutteredWord(formula, word)) {
    return absl::InvalidArgumentError(
        absl::StrCat("the path's word does not satisfy ", formula.ToString()));
  }
  return absl::OkStatus();
}

}  // namespace ltlcg::plan
