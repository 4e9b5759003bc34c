// Renders a semantic map and a plan as a PNG image (for viewers and reports that take no SVG):
// the same picture as RenderSvg without the text legend. Cells filled by class colour, the
// highlighted propositions' label regions blended in at 30 %, the cell path (dark), the
// waypoint polyline (red), start (green) and goal (red) discs. Rows are flipped so that world
// y grows upwards. An integer number of pixels per cell (at least 1), so every cell is a
// whole square; cost O(pixels). Encoded with zlib (filter 0, 8-bit RGB).
#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "client/render/svg_render.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::render {

// The PNG file's bytes. INVALID_ARGUMENT as RenderSvg; RESOURCE_EXHAUSTED above 64 M pixels.
absl::StatusOr<std::string> RenderPng(const map::SemanticGrid& grid, const PlanOverlay* plan,
                                      const RenderOptions& options = {});

}  // namespace ltlcg::render
