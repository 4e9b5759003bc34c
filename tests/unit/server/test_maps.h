// Small maps for the server unit tests, in the interchange JSON.
#pragma once

#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/map/map_json.h"
#include "core/plan/task_planner.h"
#include "gtest/gtest.h"

namespace ltlcg::server::testing {

// A width x height free room (resolution 1 m, origin 0) with a 1-cell "goal" object at
// (goal_col, goal_row) and a "hazard" class cell at (hazard_col, hazard_row) when >= 0. Both
// have radius 0, so only their own cell carries the label. "hazard" is traversable so that a
// robot can drive into it (that is what the violation test needs).
inline std::string RoomJson(int width, int height, int goal_col, int goal_row, int hazard_col = -1,
                            int hazard_row = -1) {
  std::vector<int> cells(width * height, 0);
  if (hazard_col >= 0) cells[hazard_row * width + hazard_col] = 2;
  return absl::StrCat(R"({"resolution":1,"origin":{"x":0,"y":0},"width":)", width, R"(,"height":)",
                      height, R"(,"classes":[{"id":0,"name":"free","traversable":true},)",
                      R"({"id":2,"name":"hazard","traversable":true,"radius":0}],"cells":[)",
                      absl::StrJoin(cells, ","), R"(],"objects":[{"name":"goal","cells":[{"col":)",
                      goal_col, R"(,"row":)", goal_row, R"(}],"radius":0}]})");
}

inline std::shared_ptr<const plan::PreparedMap> Prepare(const std::string& json) {
  auto grid = map::ParseMapJson(json);
  EXPECT_TRUE(grid.ok()) << grid.status();
  auto prepared = plan::PrepareMap(std::make_shared<const map::SemanticGrid>(std::move(*grid)), 0);
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  return *prepared;
}

}  // namespace ltlcg::server::testing
