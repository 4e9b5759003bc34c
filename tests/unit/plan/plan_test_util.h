// Test maps from ASCII pictures and random small maps for the planner tests.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/map/semantic_grid.h"
#include "core/plan/task_planner.h"

namespace ltlcg::plan::testing {

// One string per row (row 0 first). '.' free, '#' wall (class "null": occupied, no
// proposition), a lowercase letter: a traversable class of that name with radius 0, so
// exactly the cells drawn with it carry the proposition.
std::shared_ptr<const map::SemanticGrid> AsciiGrid(const std::vector<std::string>& rows,
                                                   double resolution = 1.0);

std::shared_ptr<const PreparedMap> Prepare(const std::vector<std::string>& rows,
                                           double resolution = 1.0);

// A random width x height map: walls with probability wall_p, otherwise one of the letters
// with probability letter_p (uniform), otherwise free.
std::vector<std::string> RandomRows(std::mt19937_64& rng, int width, int height, double wall_p,
                                    double letter_p, const std::string& letters);

}  // namespace ltlcg::plan::testing
