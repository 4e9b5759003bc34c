// Conversions between the proto messages and core's types. Pure functions, no I/O.
#pragma once

#include "absl/status/statusor.h"
#include "core/map/semantic_grid.h"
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

// A pose (metres or cell) -> the cell it is in. INVALID_ARGUMENT when absent, not finite or
// outside the map.
absl::StatusOr<map::Cell> ResolveCell(const map::SemanticGrid& grid, const pb::Pose& pose);
// The cell containing world point (x, y); INVALID_ARGUMENT outside the map.
absl::StatusOr<map::Cell> CellAtPoint(const map::SemanticGrid& grid, double x, double y);

}  // namespace ltlcg::server
