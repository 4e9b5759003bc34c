// The SVG renderer: structure of the output (classes, proposition regions, path, markers,
// legend), run-length merging, and the errors for bad plans.

#include "client/render/svg_render.h"
#include "gtest/gtest.h"

namespace ltlcg::render {
namespace {

int Count(const std::string& s, const std::string& needle) {
  int n = 0;
  for (std::size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1)) ++n;
  return n;
}

// 6 x 4, 1 m cells: free everywhere, a wall column at col 3 rows 0..2, a "sink" object at (5,3).
map::SemanticGrid TestGrid() {
  std::vector<std::int32_t> cells(24, 0);
  for (int r = 0; r < 3; ++r) cells[r * 6 + 3] = 1;
  auto g = map::SemanticGrid::Create(6, 4, 1.0, 0, 0,
                                     {{0, "free", true, 0, {}}, {1, "wall", false, 0, {}}}, cells,
                                     {{"sink", {{5, 3}}, 0}});
  EXPECT_TRUE(g.ok()) << g.status();
  return *g;
}

TEST(SvgRender, DrawsClassesRegionsPathAndLegend) {
  const map::SemanticGrid g = TestGrid();
  PlanOverlay plan;
  plan.cells = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 3}, {5, 3}};
  plan.waypoints = {{0.5, 0.5}, {3.5, 3.5}, {5.5, 3.5}};
  RenderOptions options;
  options.pixels_per_cell = 10;
  auto svg = RenderSvg(g, &plan, options);
  ASSERT_TRUE(svg.ok()) << svg.status();
  EXPECT_EQ(svg->rfind("<svg", 0), 0u);
  EXPECT_NE(svg->find("</svg>"), std::string::npos);
  // Class rectangles: rows 0..2 are free|wall|free = 3 runs each, row 3 is one run.
  const auto classes_begin = svg->find("<g id=\"classes\"");
  const auto classes_end = svg->find("</g>", classes_begin);
  EXPECT_EQ(Count(svg->substr(classes_begin, classes_end - classes_begin), "<rect"), 10);
  // The proposition regions: wall and sink (all of the map's).
  EXPECT_NE(svg->find("id=\"prop-wall\""), std::string::npos);
  EXPECT_NE(svg->find("id=\"prop-sink\""), std::string::npos);
  EXPECT_NE(svg->find("id=\"path\""), std::string::npos);
  EXPECT_EQ(Count(*svg, "<circle cx="), 3);  // one per waypoint
  EXPECT_NE(svg->find("id=\"start\""), std::string::npos);
  // Rows are flipped: the start (0.5, 0.5) is at the bottom left, y = (4 - 0.5) * 10 = 35.
  EXPECT_NE(svg->find("id=\"start\" cx=\"5.000\" cy=\"35.000\""), std::string::npos);
  EXPECT_NE(svg->find("id=\"goal\" cx=\"55.000\" cy=\"5.000\""), std::string::npos);
  EXPECT_NE(svg->find(">wall (blocked)</text>"), std::string::npos);
}

TEST(SvgRender, OnlyTheRequestedPropositions) {
  RenderOptions options;
  options.propositions = {"sink"};
  auto svg = RenderSvg(TestGrid(), nullptr, options);
  ASSERT_TRUE(svg.ok());
  EXPECT_NE(svg->find("id=\"prop-sink\""), std::string::npos);
  EXPECT_EQ(svg->find("id=\"prop-wall\""), std::string::npos);
  EXPECT_EQ(svg->find("id=\"path\""), std::string::npos);
  options.propositions = {"dragon"};
  auto bad = RenderSvg(TestGrid(), nullptr, options);
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("dragon"), std::string::npos);
}

TEST(SvgRender, RejectsPlanCellsOutsideTheMap) {
  PlanOverlay plan;
  plan.cells = {{0, 0}, {6, 0}};
  auto svg = RenderSvg(TestGrid(), &plan);
  EXPECT_EQ(svg.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ParsePlanJson, ReadsThePlanContract) {
  auto p = ParsePlanJson(
      R"({"status":"OK","cost":2.8,"cells":[[0,0],[1,1]],"waypoints":[[0.5,0.5],[1.5,1.5]]})");
  ASSERT_TRUE(p.ok()) << p.status();
  ASSERT_EQ(p->cells.size(), 2u);
  EXPECT_EQ(p->cells[1], (map::Cell{1, 1}));
  ASSERT_EQ(p->waypoints.size(), 2u);
  EXPECT_EQ(p->waypoints[1][0], 1.5);
  EXPECT_FALSE(ParsePlanJson("not json").ok());
  EXPECT_FALSE(ParsePlanJson(R"({"cells":[[1]]})").ok());
  auto infeasible = ParsePlanJson(R"({"status":"INFEASIBLE","diagnosis":"wall"})");
  ASSERT_FALSE(infeasible.ok());
  EXPECT_NE(infeasible.status().message().find("wall"), std::string::npos);
}

}  // namespace
}  // namespace ltlcg::render
