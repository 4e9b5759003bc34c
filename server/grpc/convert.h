// Conversions between the proto messages and core's types. Pure functions, no I/O.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"
#include "core/map/class_table.h"
#include "core/map/projection.h"
#include "core/map/semantic_grid.h"
#include "core/map/semantic_octree.h"
#include "core/plan/task_planner.h"
#include "core/translate/translator.h"
#include "ltlcodegen/v1/planner.pb.h"
#include "server/grpc/session_store.h"

namespace ltlcg::server {

namespace pb = ::ltlcodegen::v1;

void FillMapInfo(const SessionMap& map, pb::MapInfo* out);
void FillSession(const Session& session, pb::Session* out);
// Plan result (status kOk) -> response fields (formula, path, timings; not `translation`).
void FillPlan(const plan::PlanResult& result, const ltl::Formula& formula, pb::PlanResponse* out);
void FillTranslation(const translate::TranslationResult& result, const std::string& model,
                     pb::TranslateResponse* out);

translate::TranslateMode ModeFromProto(pb::TranslateMode mode);
translate::PromptVariant VariantFromProto(pb::PromptVariant variant);
pb::TranslationStatus StatusToProto(translate::TranslationStatus status);
plan::Connectivity ConnectivityFromProto(pb::Connectivity c);

// --- Requests -> core (every decoder of a client's bytes; fuzzed by
// tests/fuzz/fuzz_proto_handlers)

// The projection band; both bounds 0 (unset) keep core's defaults (0.1 m, 2.0 m).
map::ProjectionOptions ProjectionFromProto(const pb::ProjectionOptions& p);
// Class table + palette of a 3D upload. Palette ids without a class get a class "class_<id>"
// (occupied); a class may carry one colour (the first palette entry naming it).
absl::StatusOr<map::ClassTable> ClassesFromProto(const pb::ProjectionOptions& p);
// Map bytes of `format` (grid JSON or OctoMap) -> a validated grid under `limits`; a map over
// the cell limit is RESOURCE_EXHAUSTED, any other defect INVALID_ARGUMENT.
absl::StatusOr<map::SemanticGrid> DecodeMap(pb::MapFormat format, const std::string& data,
                                            const pb::ProjectionOptions& projection,
                                            const map::MapLimits& limits);
// StreamPointCloud: the options of the first chunk -> the fused octree's options.
map::SemanticOctreeOptions OctreeOptionsFromProto(const pb::PointCloudOptions& options);
// One scan's points (float coordinates, as sent) and its sensor origin.
std::vector<map::LabelledPoint> ScanPoints(const pb::LabelledScan& scan);
std::array<double, 3> ScanOrigin(const pb::LabelledScan& scan);
// The fused octree -> the session's grid (over the cell limit: RESOURCE_EXHAUSTED).
absl::StatusOr<map::SemanticGrid> ProjectPointCloud(const map::SemanticOctree& octree,
                                                    const pb::PointCloudOptions& options,
                                                    const map::MapLimits& limits);
// Formula text (Spot infix or LBT prefix) under the service's size limits: over max_bytes
// or max_nodes is RESOURCE_EXHAUSTED, a parse error INVALID_ARGUMENT ("formula: ...").
absl::StatusOr<ltl::Formula> ParseFormulaWithinLimits(const std::string& text, int max_bytes,
                                                      int max_nodes);

// A pose (metres or cell) -> the cell it is in. INVALID_ARGUMENT when absent, not finite or
// outside the map.
absl::StatusOr<map::Cell> ResolveCell(const map::SemanticGrid& grid, const pb::Pose& pose);
// The cell containing world point (x, y); INVALID_ARGUMENT outside the map.
absl::StatusOr<map::Cell> CellAtPoint(const map::SemanticGrid& grid, double x, double y);

}  // namespace ltlcg::server
