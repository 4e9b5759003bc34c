// SemanticGrid validation and the map interchange JSON (reader defaults, every error, round
// trip of the canonical writer).
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "core/map/map_json.h"
#include "core/map/semantic_grid.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ltlcg::map {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<SemanticClass> Classes() {
  return {{0, "free", true, 0, Reserved::kNone}, {3, "chair", false, 1.0, Reserved::kNone}};
}

absl::Status CreateStatus(std::int32_t w, std::int32_t h, double res,
                          std::vector<SemanticClass> cls, std::vector<std::int32_t> cells,
                          std::vector<ObjectInstance> objects = {}, MapLimits limits = {},
                          double ox = 0, double oy = 0) {
  return SemanticGrid::Create(w, h, res, ox, oy, std::move(cls), std::move(cells),
                              std::move(objects), limits)
      .status();
}

TEST(SemanticGridTest, CreateRejectsEachInvariant) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(CreateStatus(0, 2, 1, Classes(), {}).message(), HasSubstr("positive"));
  EXPECT_THAT(CreateStatus(2, -1, 1, Classes(), {}).message(), HasSubstr("positive"));
  // 2^31-1 squared overflows 32 bits; the check must use 64-bit arithmetic.
  EXPECT_THAT(CreateStatus(2147483647, 2147483647, 1, Classes(), {}).message(),
              HasSubstr("over the limit"));
  MapLimits small;
  small.max_cells = 3;
  EXPECT_THAT(CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {}, small).message(),
              HasSubstr("over the limit of 3"));
  // Limits are RESOURCE_EXHAUSTED (the map may be well formed, just too big); defects are
  // INVALID_ARGUMENT. Callers map codes, never messages.
  EXPECT_EQ(CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {}, small).code(),
            absl::StatusCode::kResourceExhausted);
  EXPECT_EQ(CreateStatus(0, 2, 1, Classes(), {}).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(CreateStatus(1, 1, nan, Classes(), {0}).message(), HasSubstr("resolution"));
  EXPECT_THAT(CreateStatus(1, 1, 0, Classes(), {0}).message(), HasSubstr("resolution"));
  EXPECT_THAT(CreateStatus(1, 1, -1, Classes(), {0}).message(), HasSubstr("resolution"));
  EXPECT_THAT(CreateStatus(1, 1, inf, Classes(), {0}).message(), HasSubstr("resolution"));
  EXPECT_THAT(CreateStatus(1, 1, 1, Classes(), {0}, {}, {}, nan, 0).message(), HasSubstr("origin"));
  EXPECT_THAT(CreateStatus(2, 2, 1, Classes(), {0, 0, 0}).message(),
              HasSubstr("cells has 3 entries, expected width x height = 4"));
  EXPECT_THAT(CreateStatus(2, 1, 1, Classes(), {0, 7}).message(),
              HasSubstr("cells[1] (col 1, row 0): unknown class id 7"));
  EXPECT_THAT(CreateStatus(1, 1, 1, {}, {0}).message(), HasSubstr("class table is empty"));
  auto dup_id = Classes();
  dup_id[1].id = 0;
  EXPECT_THAT(CreateStatus(1, 1, 1, dup_id, {0}).message(), HasSubstr("duplicate class id 0"));
  auto dup_name = Classes();
  dup_name[1].name = "FREE";
  EXPECT_THAT(CreateStatus(1, 1, 1, dup_name, {0}).message(),
              HasSubstr("duplicate class name 'FREE'"));
  auto bad_radius = Classes();
  bad_radius[1].radius = nan;
  EXPECT_THAT(CreateStatus(1, 1, 1, bad_radius, {0}).message(), HasSubstr("classes[1]"));
  bad_radius[1].radius = -0.5;
  EXPECT_THAT(CreateStatus(1, 1, 1, bad_radius, {0}).message(), HasSubstr("radius"));
  auto empty_name = Classes();
  empty_name[1].name = "";
  EXPECT_THAT(CreateStatus(1, 1, 1, empty_name, {0}).message(), HasSubstr("empty name"));
  auto wide_ids = Classes();
  wide_ids[1].id = 2000000000;
  EXPECT_THAT(CreateStatus(1, 1, 1, wide_ids, {0}).message(), HasSubstr("span"));

  EXPECT_THAT(CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {{"chair", {{0, 0}}, 0}}).message(),
              HasSubstr("already used"));
  EXPECT_THAT(
      CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {{"o", {{0, 0}}, 0}, {"o", {}, 0}}).message(),
      HasSubstr("objects[1]: proposition name 'o'"));
  EXPECT_THAT(CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {{"o", {{2, 0}}, 0}}).message(),
              HasSubstr("objects[0] ('o').cells[0]: (col 2, row 0) is outside"));
  EXPECT_THAT(CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {{"o", {{0, -1}}, 0}}).message(),
              HasSubstr("outside"));
  EXPECT_THAT(CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {{"o", {}, inf}}).message(),
              HasSubstr("radius"));
  EXPECT_THAT(CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {{"Unknown", {}, 0}}).message(),
              HasSubstr("reserved"));
  MapLimits few;
  few.max_objects = 1;
  EXPECT_THAT(
      CreateStatus(2, 2, 1, Classes(), {0, 0, 0, 0}, {{"o", {}, 0}, {"p", {}, 0}}, few).message(),
      HasSubstr("over the limit of 1"));
}

TEST(SemanticGridTest, AccessorsAndPropositionOrder) {
  std::vector<SemanticClass> cls = {{5, "table", false, 1, Reserved::kNone},
                                    {-2, "Free", true, 0, Reserved::kNone},
                                    {7, "null", false, 0, Reserved::kNone},
                                    {9, "UNKNOWN", false, 0, Reserved::kNone},
                                    {1, "chair", false, 1, Reserved::kNone}};
  auto g = SemanticGrid::Create(3, 2, 0.5, -1.0, 2.0, cls, {-2, 5, 1, 7, 9, -2},
                                {{"goal", {{2, 1}}, 0}});
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_THAT(g->Propositions(), ElementsAre("table", "chair", "goal"));
  EXPECT_EQ(g->ClassById(-2).reserved, Reserved::kFree);
  EXPECT_EQ(g->ClassById(7).reserved, Reserved::kNull);
  EXPECT_EQ(g->ClassById(9).reserved, Reserved::kUnknown);
  EXPECT_EQ(g->ClassById(5).name, "table");
  EXPECT_EQ(g->ClassIdAt({1, 0}), 5);
  EXPECT_EQ(g->ClassIdAt({0, 1}), 7);
  EXPECT_TRUE(g->Traversable({0, 0}));
  EXPECT_FALSE(g->Traversable({1, 0}));
  EXPECT_DOUBLE_EQ(g->CenterX({0, 0}), -0.75);
  EXPECT_DOUBLE_EQ(g->CenterY({2, 1}), 2.75);
  ASSERT_TRUE(g->CellAt(-1.0, 2.0).has_value());
  EXPECT_EQ(*g->CellAt(-1.0, 2.0), (Cell{0, 0}));
  EXPECT_EQ(*g->CellAt(0.49, 2.99), (Cell{2, 1}));
  EXPECT_FALSE(g->CellAt(0.5, 2.0).has_value());  // right edge is exclusive
  EXPECT_FALSE(g->CellAt(-1.01, 2.0).has_value());
  EXPECT_FALSE(g->CellAt(std::nan(""), 2.0).has_value());
  EXPECT_FALSE(g->CellAt(1e300, 2.0).has_value());
  EXPECT_EQ(g->CellOf(g->Index({2, 1})), (Cell{2, 1}));
}

constexpr const char* kIssueExample =
    R"({"resolution":0.5,"origin":{"x":0,"y":0},"width":4,"height":3,
        "classes":[{"id":0,"name":"free","traversable":true},
                   {"id":3,"name":"chair","traversable":false,"radius":1.0}],
        "cells":[0,0,0,0, 0,3,3,0, 0,0,0,0],
        "objects":[{"name":"objective_1","cells":[{"col":3,"row":2}],"radius":0}]})";

TEST(MapJsonTest, ParsesTheIssueExample) {
  auto g = ParseMapJson(kIssueExample);
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_EQ(g->width(), 4);
  EXPECT_EQ(g->height(), 3);
  EXPECT_EQ(g->ClassIdAt({1, 1}), 3);
  EXPECT_EQ(g->ClassIdAt({0, 1}), 0);
  ASSERT_EQ(g->objects().size(), 1u);
  EXPECT_EQ(g->objects()[0].cells[0], (Cell{3, 2}));
  EXPECT_EQ(g->objects()[0].radius, 0);
  EXPECT_THAT(g->Propositions(), ElementsAre("chair", "objective_1"));
}

TEST(MapJsonTest, Defaults) {
  auto g = ParseMapJson(R"({"resolution":0.25,"width":2,"height":1,
      "classes":[{"id":0,"name":"Free"},{"id":1,"name":"door"},{"id":2,"name":"null"}],
      "cells":[0,1],"objects":[{"name":"o","cells":[]}]})");
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_EQ(g->origin_x(), 0);
  EXPECT_EQ(g->origin_y(), 0);
  EXPECT_TRUE(g->ClassById(0).traversable);   // free without the flag is traversable
  EXPECT_FALSE(g->ClassById(1).traversable);  // anything else without the flag is not
  EXPECT_FALSE(g->ClassById(2).traversable);
  EXPECT_DOUBLE_EQ(g->ClassById(1).radius, 0.375);  // 1.5 x resolution
  EXPECT_DOUBLE_EQ(g->objects()[0].radius, 0.375);
}

std::string ErrorOf(const std::string& json, MapLimits limits = {}) {
  auto g = ParseMapJson(json, limits);
  EXPECT_FALSE(g.ok()) << json;
  return std::string(g.status().message());
}

TEST(MapJsonTest, EveryErrorNamesItsField) {
  const std::string cls = R"("classes":[{"id":0,"name":"free"}])";
  EXPECT_THAT(ErrorOf("{"), HasSubstr("not valid JSON"));
  EXPECT_THAT(ErrorOf("[1]"), HasSubstr("top level"));
  EXPECT_THAT(ErrorOf(R"({"width":1,"height":1,)" + cls + R"(,"cells":[0]})"),
              HasSubstr("resolution: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":"x","width":1,"height":1,)" + cls + R"(,"cells":[0]})"),
              HasSubstr("resolution: expected a number, got string"));
  EXPECT_THAT(ErrorOf(R"({"resolution":0,"width":1,"height":1,)" + cls + R"(,"cells":[0]})"),
              HasSubstr("resolution: must be finite and positive"));
  EXPECT_THAT(
      ErrorOf(R"({"resolution":1,"origin":[0,0],"width":1,"height":1,)" + cls + R"(,"cells":[0]})"),
      HasSubstr("origin: expected an object"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"origin":{"x":0},"width":1,"height":1,)" + cls +
                      R"(,"cells":[0]})"),
              HasSubstr("origin.y: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1.5,"height":1,)" + cls + R"(,"cells":[0]})"),
              HasSubstr("width: expected an integer, got 1.5"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":0,"height":1,)" + cls + R"(,"cells":[]})"),
              HasSubstr("width: 0 is out of range"));
  EXPECT_THAT(
      ErrorOf(R"({"resolution":1,"width":1,"height":99999999999,)" + cls + R"(,"cells":[0]})"),
      HasSubstr("height: 99999999999 is out of range"));
  MapLimits small;
  small.max_cells = 100;
  EXPECT_THAT(
      ErrorOf(R"({"resolution":1,"width":100,"height":100,)" + cls + R"(,"cells":[0]})", small),
      HasSubstr("10000 cells, over the limit of 100"));
  EXPECT_EQ(
      ParseMapJson(R"({"resolution":1,"width":100,"height":100,)" + cls + R"(,"cells":[0]})", small)
          .status()
          .code(),
      absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,"cells":[0]})"),
              HasSubstr("classes: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,"classes":{},"cells":[0]})"),
              HasSubstr("classes: expected an array"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,"classes":[3],"cells":[0]})"),
              HasSubstr("classes[0]: expected an object"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,"classes":[{"name":"free"}],
                          "cells":[0]})"),
              HasSubstr("classes[0].id: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,"classes":[{"id":0}],
                          "cells":[0]})"),
              HasSubstr("classes[0].name: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,
                          "classes":[{"id":0,"name":"free","traversable":1}],"cells":[0]})"),
              HasSubstr("classes[0].traversable: expected true or false"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,
                          "classes":[{"id":0,"name":"free","radius":"big"}],"cells":[0]})"),
              HasSubstr("classes[0].radius: expected a number"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,)" + cls + "}"),
              HasSubstr("cells: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":2,"height":2,)" + cls + R"(,"cells":[0,0]})"),
              HasSubstr("cells: has 2 entries, expected width x height = 2 x 2 = 4"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":2,"height":1,)" + cls + R"(,"cells":[0,"a"]})"),
              HasSubstr("cells[1]: expected an integer"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":2,"height":1,)" + cls + R"(,"cells":[0,1.5]})"),
              HasSubstr("cells[1]: expected an integer, got 1.5"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":2,"height":1,)" + cls + R"(,"cells":[0,[0]]})"),
              HasSubstr("cells[1]: expected an integer, got array"));
  EXPECT_THAT(
      ErrorOf(R"({"resolution":1,"width":2,"height":1,)" + cls + R"(,"cells":[-3000000000,0]})"),
      HasSubstr("cells[0]: -3000000000 is out of range"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,)" + cls + R"(,"cells":7})"),
              HasSubstr("cells: expected an array, got number"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":2,"height":1,)" + cls + R"(,"cells":[0,5]})"),
              HasSubstr("cells[1] (col 1, row 0): unknown class id 5"));
  EXPECT_THAT(
      ErrorOf(R"({"resolution":1,"width":1,"height":1,)" + cls + R"(,"cells":[0],"objects":{}})"),
      HasSubstr("objects: expected an array"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,)" + cls +
                      R"(,"cells":[0],"objects":[{"name":"o"}]})"),
              HasSubstr("objects[0].cells: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,)" + cls +
                      R"(,"cells":[0],"objects":[{"name":"o","cells":[[0,0]]}]})"),
              HasSubstr("objects[0].cells[0]: expected"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,)" + cls +
                      R"(,"cells":[0],"objects":[{"name":"o","cells":[{"col":0}]}]})"),
              HasSubstr("objects[0].cells[0].row: missing"));
  EXPECT_THAT(ErrorOf(R"({"resolution":1,"width":1,"height":1,)" + cls +
                      R"(,"cells":[0],"objects":[{"name":"o","cells":[{"col":0,"row":1}]}]})"),
              HasSubstr("objects[0] ('o').cells[0]: (col 0, row 1) is outside"));
}

// Random valid grids: the canonical writer's output parses back to the same grid, and writing
// that again gives the same bytes.
TEST(MapJsonTest, CanonicalRoundTripOnRandomGrids) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const std::int32_t w = 1 + static_cast<std::int32_t>(rng() % 12);
    const std::int32_t h = 1 + static_cast<std::int32_t>(rng() % 12);
    std::uniform_real_distribution<double> real(-100, 100);
    std::vector<SemanticClass> cls = {
        {-1, "free", true, 0, Reserved::kNone},
        {4, "unknown", false, 0.1, Reserved::kNone},
        {9, "a \"quoted\" name", rng() % 2 == 0, 0.3, Reserved::kNone},
        {2, "b", false, std::abs(real(rng)), Reserved::kNone}};
    std::vector<std::int32_t> cells(static_cast<std::size_t>(w) * h);
    for (auto& c : cells) c = cls[rng() % cls.size()].id;
    std::vector<ObjectInstance> objects;
    for (int k = 0; k < static_cast<int>(rng() % 3); ++k) {
      ObjectInstance o{"obj_" + std::to_string(k), {}, std::abs(real(rng)) / 7};
      for (int j = 0; j < static_cast<int>(rng() % 4); ++j) {
        o.cells.push_back(
            {static_cast<std::int32_t>(rng() % w), static_cast<std::int32_t>(rng() % h)});
      }
      objects.push_back(o);
    }
    auto g = SemanticGrid::Create(w, h, 0.05 + std::abs(real(rng)) / 3, real(rng), real(rng), cls,
                                  cells, objects);
    ASSERT_TRUE(g.ok()) << g.status();
    const std::string json = MapToJson(*g);
    auto back = ParseMapJson(json);
    ASSERT_TRUE(back.ok()) << back.status() << "\n" << json;
    EXPECT_EQ(back->width(), w);
    EXPECT_EQ(back->height(), h);
    EXPECT_EQ(back->resolution(), g->resolution());
    EXPECT_EQ(back->origin_x(), g->origin_x());
    EXPECT_EQ(back->origin_y(), g->origin_y());
    EXPECT_EQ(back->cells(), g->cells());
    ASSERT_EQ(back->classes().size(), cls.size());
    for (std::size_t i = 0; i < cls.size(); ++i) {
      EXPECT_EQ(back->classes()[i].id, g->classes()[i].id);
      EXPECT_EQ(back->classes()[i].name, g->classes()[i].name);
      EXPECT_EQ(back->classes()[i].traversable, g->classes()[i].traversable);
      EXPECT_EQ(back->classes()[i].radius, g->classes()[i].radius);
      EXPECT_EQ(back->classes()[i].reserved, g->classes()[i].reserved);
    }
    ASSERT_EQ(back->objects().size(), objects.size());
    for (std::size_t i = 0; i < objects.size(); ++i) {
      EXPECT_EQ(back->objects()[i].name, objects[i].name);
      EXPECT_EQ(back->objects()[i].cells, objects[i].cells);
      EXPECT_EQ(back->objects()[i].radius, objects[i].radius);
    }
    EXPECT_EQ(MapToJson(*back), json);
  }
}

TEST(MapJsonTest, CanonicalFormIsCompactAndOrdered) {
  auto g = ParseMapJson(kIssueExample);
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(MapToJson(*g),
            R"({"resolution":0.5,"origin":{"x":0,"y":0},"width":4,"height":3,"classes":[)"
            R"({"id":0,"name":"free","traversable":true,"radius":0.75},)"
            R"({"id":3,"name":"chair","traversable":false,"radius":1}],)"
            R"("cells":[0,0,0,0,0,3,3,0,0,0,0,0],)"
            R"("objects":[{"name":"objective_1","cells":[{"col":3,"row":2}],"radius":0}]})");
}

}  // namespace
}  // namespace ltlcg::map
