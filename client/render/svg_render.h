// Renders a semantic map, its proposition regions and a plan as a standalone SVG, because
// people would rather look at a plan than read one. One function, no state:
//   - cells filled by class (colour per class, runs of equal cells in a row merged into one
//     rectangle, so the output is O(runs) rather than O(cells));
//   - for each highlighted proposition, the cells where it holds (the label map l(x)) as a
//     translucent overlay in that proposition's colour with its outline;
//   - the plan: the cell-centre path, the waypoints, start (green) and goal (red) markers;
//   - a legend of classes and propositions.
// World y grows upwards; SVG y grows downwards, so rows are flipped.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/map/labels.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::render {

struct PlanOverlay {
  std::vector<map::Cell> cells;
  std::vector<std::array<double, 2>> waypoints;  // world metres
};

struct RenderOptions {
  // Propositions whose regions are drawn; empty = every proposition of the map.
  std::vector<std::string> propositions;
  double pixels_per_cell = 0;  // 0 = fit the longer side to ~900 px
  std::string title;
};

// What both renderers draw, checked: the map's labels, the propositions to highlight and their
// indices in labels.propositions. INVALID_ARGUMENT when a plan cell lies outside the map or a
// proposition is not the map's.
struct ResolvedOverlay {
  map::LabelMap labels;
  std::vector<std::string> propositions;
  std::vector<std::uint32_t> prop_index;
};
absl::StatusOr<ResolvedOverlay> ResolveOverlay(const map::SemanticGrid& grid,
                                               const PlanOverlay* plan,
                                               const RenderOptions& options);
// options.pixels_per_cell, or the scale that fits the longer side to ~900 px.
double PixelsPerCell(const map::SemanticGrid& grid, const RenderOptions& options);

// INVALID_ARGUMENT when a plan cell lies outside the map or a proposition is not the map's.
absl::StatusOr<std::string> RenderSvg(const map::SemanticGrid& grid, const PlanOverlay* plan,
                                      const RenderOptions& options = {});

// Parses the `ltlcg plan --json` / `ltlcg rpc plan --json` output ("cells": [[col,row],..],
// "waypoints": [[x,y],..]). An INFEASIBLE plan is an error naming its diagnosis.
absl::StatusOr<PlanOverlay> ParsePlanJson(const std::string& json);

}  // namespace ltlcg::render
