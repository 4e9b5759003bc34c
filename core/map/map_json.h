// The map interchange JSON (issue 3; also the gRPC message's JSON form):
//   {"resolution":0.5,"origin":{"x":0,"y":0},"width":W,"height":H,
//    "classes":[{"id":0,"name":"free","traversable":true},
//               {"id":3,"name":"chair","traversable":false,"radius":1.0}],
//    "cells":[row-major class ids, index = row*W + col],
//    "objects":[{"name":"objective_1","cells":[{"col":3,"row":2}],"radius":0}]}
//
// Defaults when a field is absent: "origin" (0, 0); "objects" none; a class's or an object's
// "radius" 1.5 x resolution; a class's "traversable" true for the reserved class "free" and
// false for every other class (an absent flag must never make an obstacle drivable).
// Unknown keys are ignored so newer writers stay readable. Errors name the field and index.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::map {

// Parses and validates (SemanticGrid::Create) a map. Linear in the input size.
absl::StatusOr<SemanticGrid> ParseMapJson(std::string_view json, const MapLimits& limits = {});

// Canonical form: keys in the order above, every optional field written explicitly, numbers in
// shortest round-trip form, no whitespace. ParseMapJson(MapToJson(g)) reproduces g exactly.
std::string MapToJson(const SemanticGrid& grid);

}  // namespace ltlcg::map
