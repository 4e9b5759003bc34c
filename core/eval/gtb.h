// GameTraversalBenchmark (Nasir et al., NeurIPS 2024) run the way the LTLCodeGen paper ran it
// (section V-B): each map becomes a semantic grid (walkable tiles and the player start '@'
// traversable, every other tile occupied), each objective an object instance "objective_i" at
// its exact (row, col) with radius 0, and the instruction "Complete objective_1, then complete
// objective_2, ..." is translated into LTL by a pluggable translator and planned with the
// product-graph A* (core/plan).
//
// Scoring (accuracy): objective i counts as reached if the path stands on its exact cell at a
// time no earlier than the previously counted objective (objectives scored in order; one that
// cannot be reached is skipped, the rest still count). Accuracy = reached / all objectives;
// MPL = mean number of moves of the paths that complete every objective.
//
// Maps the planner cannot solve are explained: objectives out of range or on non-walkable
// tiles (dataset quirks), objectives unreachable from the start, and sequencing conflicts
// (an earlier objective reachable only through a later one, which the "then" idiom forbids).
// When the full task is infeasible, the map is planned again with the objectives that can be
// placed and reached, so the score reflects what the map allows.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"
#include "core/plan/grid_graph.h"
#include "core/util/cancel.h"
#include "nlohmann/json.hpp"

namespace ltlcg::eval {

struct GtbObjective {
  std::string text;
  char tile = 0;
  int row = 0, col = 0;
};

struct GtbMap {
  int index = 0;  // position in the benchmark file
  std::string experiment_id;
  std::vector<std::string> rows;  // environment lines
  std::string walkable;           // walkable tile characters
  std::vector<GtbObjective> objectives;
  int benchmark_path_length = 0;  // the benchmark's own A* path length
};

// Parses traversal_benchmark.json. INVALID_ARGUMENT naming the map and field on bad input.
absl::StatusOr<std::vector<GtbMap>> ParseGtb(std::string_view json_text);

// instruction + object proposition names (objective_1, ...) -> formula. A non-OK status is a
// translation failure of that map (reported, the run goes on).
using GtbTranslator = std::function<absl::StatusOr<ltl::Formula>(
    const std::string& instruction, const std::vector<std::string>& objects)>;

// The paper's instruction for these objective names.
std::string GtbInstruction(const std::vector<std::string>& objects);

// Reference translation without an LLM. kStrict is the "then" idiom of the paper's prompts:
// F(o1 & F(o2 & ...)) and, for each consecutive pair, !o_{i+1} U o_i (a later objective may
// not be reached before the earlier one). kLoose is the plain sequence F(o1 & F(o2 & ...)).
enum class Sequencing { kStrict, kLoose };
ltl::Formula SequenceFormula(const std::vector<std::string>& objects, Sequencing sequencing);
GtbTranslator ReferenceTranslator(Sequencing sequencing);

struct GtbOptions {
  int first_map = 2, last_map = 150;                         // inclusive, as the benchmark's runner
  plan::Connectivity connectivity = plan::Connectivity::k4;  // the benchmark's moves
};

struct GtbMapResult {
  int index = 0;
  std::string experiment_id;
  std::string status;  // OK | PARTIAL | INFEASIBLE | TRANSLATION_FAILED | BAD_MAP
  int objectives = 0, reached = 0;
  int path_length = -1;  // moves; -1 without a path
  double cost = 0;
  std::string formula;  // of the plan that was executed (Spot syntax)
  std::string explanation;
  std::vector<std::string> quirks;
  double plan_ms = 0;
};

struct GtbReport {
  std::vector<GtbMapResult> maps;
  int objectives = 0, reached = 0, solved_maps = 0;
  double accuracy = 0;          // percent
  double mean_path_length = 0;  // over maps with status OK
};

absl::StatusOr<GtbReport> RunGtb(const std::vector<GtbMap>& maps, const GtbTranslator& translator,
                                 const GtbOptions& options = {}, const CancelToken& cancel = {});

nlohmann::ordered_json GtbReportToJson(const GtbReport& report);

}  // namespace ltlcg::eval
