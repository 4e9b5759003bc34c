// Exact EDT vs brute force, labels on hand-computed maps and vs brute force, safety margins vs
// brute force.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "core/map/distance_transform.h"
#include "core/map/labels.h"
#include "core/map/safety.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/unit/map/test_util.h"

namespace ltlcg::map {
namespace {

using ::testing::ElementsAre;
using testing::GridFromArt;

std::vector<std::int64_t> BruteForceEdt(int w, int h, const std::vector<std::uint8_t>& seeds) {
  std::vector<std::int64_t> out(static_cast<std::size_t>(w) * h, kEdtInfinity);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int sy = 0; sy < h; ++sy)
        for (int sx = 0; sx < w; ++sx)
          if (seeds[static_cast<std::size_t>(sy) * w + sx]) {
            const std::int64_t d =
                std::int64_t{x - sx} * (x - sx) + std::int64_t{y - sy} * (y - sy);
            auto& o = out[static_cast<std::size_t>(y) * w + x];
            o = std::min(o, d);
          }
  return out;
}

TEST(DistanceTransformTest, MatchesBruteForceOnRandomGrids) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 24), h = 1 + static_cast<int>(rng() % 24);
    // Densities from empty to full, including single seeds.
    const double density =
        trial % 10 == 0 ? 0.0 : std::pow(static_cast<double>(rng() % 100) / 100, 3);
    std::bernoulli_distribution seed(density);
    std::vector<std::uint8_t> seeds(static_cast<std::size_t>(w) * h);
    for (auto& s : seeds) s = seed(rng);
    if (trial % 10 == 1) seeds[rng() % seeds.size()] = 1;
    ASSERT_EQ(SquaredDistanceTransform(w, h, seeds), BruteForceEdt(w, h, seeds))
        << "trial " << trial << " " << w << "x" << h;
  }
}

TEST(DistanceTransformTest, LongThinGrids) {
  std::vector<std::uint8_t> seeds(1000, 0);
  seeds[3] = 1;
  seeds[900] = 1;
  auto d = SquaredDistanceTransform(1000, 1, seeds);
  EXPECT_EQ(d[0], 9);
  EXPECT_EQ(d[451], 448 * 448);
  EXPECT_EQ(d[452], 448 * 448);
  EXPECT_EQ(d[999], 99 * 99);
  auto col = SquaredDistanceTransform(1, 1000, seeds);
  EXPECT_EQ(col, d);
}

std::set<std::string> LabelAt(const LabelMap& l, const SemanticGrid& g, Cell c) {
  std::set<std::string> out;
  for (auto p : l.label_sets[l.cell_label[static_cast<std::size_t>(g.Index(c))]]) {
    out.insert(l.propositions[p]);
  }
  return out;
}

TEST(LabelsTest, RadiusExactlyOnTheBoundaryCounts) {
  // One 'a' cell; radius 2 cells exactly (1.0 m at 0.5 m). Cells at distance 2 are in, cells
  // at sqrt(5) > 2 are out; (1,1) offsets at sqrt(2) are in.
  auto g = GridFromArt(
      {".......", ".......", ".......", "...a...", ".......", ".......", "......."}, 0.5, 1.0);
  auto l = ComputeLabels(g);
  ASSERT_TRUE(l.ok()) << l.status();
  const std::set<std::string> a = {"a"}, none = {};
  EXPECT_EQ(LabelAt(*l, g, {3, 3}), a);
  EXPECT_EQ(LabelAt(*l, g, {5, 3}), a);  // distance 2: on the boundary
  EXPECT_EQ(LabelAt(*l, g, {3, 1}), a);
  EXPECT_EQ(LabelAt(*l, g, {4, 4}), a);
  EXPECT_EQ(LabelAt(*l, g, {5, 4}), none);  // sqrt(5)
  EXPECT_EQ(LabelAt(*l, g, {6, 3}), none);
  EXPECT_EQ(LabelAt(*l, g, {0, 0}), none);
  // Label 0 is the empty set; {a} is the only other set.
  EXPECT_THAT(l->label_sets,
              ElementsAre(std::vector<std::uint32_t>{}, std::vector<std::uint32_t>{1}));
  EXPECT_THAT(l->propositions, ElementsAre("wall", "a", "b", "c", "d", "e"));
}

TEST(LabelsTest, DecimalRadiusBoundaryIsNotLostToRounding) {
  // 0.3 / 0.1 rounds to 2.9999999999999996; the cell exactly 0.3 m away must still count.
  std::vector<SemanticClass> cls = {{0, "free", true, 0, Reserved::kNone},
                                    {1, "tv", false, 0.3, Reserved::kNone}};
  std::vector<std::int32_t> cells(10, 0);
  cells[0] = 1;
  auto g = SemanticGrid::Create(10, 1, 0.1, 0, 0, cls, cells, {});
  ASSERT_TRUE(g.ok());
  auto l = ComputeLabels(*g);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(LabelAt(*l, *g, {3, 0}), std::set<std::string>{"tv"});
  EXPECT_EQ(LabelAt(*l, *g, {4, 0}), std::set<std::string>{});
}

TEST(LabelsTest, ObjectsVersusClassesAndZeroRadius) {
  // Two chairs ('a'); the object "chair_2" is only the right one, with radius 0: it holds on
  // its own cell only, while the class proposition a holds around both chairs.
  auto g = GridFromArt({"a...a"}, 1.0, 1.0, {{"chair_2", {{4, 0}}, 0.0}});
  auto l = ComputeLabels(g);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(LabelAt(*l, g, {0, 0}), (std::set<std::string>{"a"}));
  EXPECT_EQ(LabelAt(*l, g, {1, 0}), (std::set<std::string>{"a"}));
  EXPECT_EQ(LabelAt(*l, g, {2, 0}), (std::set<std::string>{}));
  EXPECT_EQ(LabelAt(*l, g, {3, 0}), (std::set<std::string>{"a"}));
  EXPECT_EQ(LabelAt(*l, g, {4, 0}), (std::set<std::string>{"a", "chair_2"}));
  // A zero-radius class: only its own cells.
  auto walls = GridFromArt({"#..", "..."});
  auto lw = ComputeLabels(walls);
  ASSERT_TRUE(lw.ok());
  EXPECT_EQ(LabelAt(*lw, walls, {0, 1}), (std::set<std::string>{"wall"}));
  EXPECT_EQ(LabelAt(*lw, walls, {1, 1}), (std::set<std::string>{}));
  EXPECT_EQ(LabelAt(*lw, walls, {0, 0}), (std::set<std::string>{}));
}

TEST(LabelsTest, OverlapsMakeDistinctSetsOnlyOnce) {
  auto g = GridFromArt({"a.b", "...", "..."}, 1.0, 1.0);
  auto l = ComputeLabels(g);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(LabelAt(*l, g, {1, 2}), (std::set<std::string>{"a", "b"}));
  EXPECT_EQ(LabelAt(*l, g, {1, 1}), (std::set<std::string>{}));  // sqrt(2) > 1
  // Every set listed is used by some cell (except possibly label 0), and sets are distinct.
  std::set<std::vector<std::uint32_t>> distinct(l->label_sets.begin(), l->label_sets.end());
  EXPECT_EQ(distinct.size(), l->label_sets.size());
  std::vector<int> used(l->label_sets.size(), 0);
  for (auto id : l->cell_label) used[id] = 1;
  for (std::size_t i = 1; i < used.size(); ++i) EXPECT_TRUE(used[i]) << i;
  EXPECT_TRUE(l->label_sets[0].empty());
}

TEST(LabelsTest, MatchesBruteForceDefinitionOnRandomMaps) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 150; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 20), h = 1 + static_cast<int>(rng() % 20);
    const double res = std::vector<double>{0.1, 0.25, 0.5, 1.0}[rng() % 4];
    std::vector<SemanticClass> cls = {{0, "free", true, 0, Reserved::kNone},
                                      {1, "null", false, 0, Reserved::kNone}};
    const int nclasses = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < nclasses; ++k) {
      cls.push_back({10 + k, "c" + std::to_string(k), false,
                     res * static_cast<double>(rng() % 9) / 2, Reserved::kNone});
    }
    std::vector<std::int32_t> cells(static_cast<std::size_t>(w) * h);
    for (auto& c : cells) {
      const auto roll = rng() % 20;
      c = roll < 14 ? 0 : roll < 16 ? 1 : cls[2 + rng() % nclasses].id;
    }
    std::vector<ObjectInstance> objects;
    for (int k = 0; k < static_cast<int>(rng() % 3); ++k) {
      ObjectInstance o{"o" + std::to_string(k), {}, res * static_cast<double>(rng() % 7) / 2};
      for (int j = 0; j < static_cast<int>(rng() % 3); ++j) {
        o.cells.push_back(
            {static_cast<std::int32_t>(rng() % w), static_cast<std::int32_t>(rng() % h)});
      }
      objects.push_back(o);
    }
    auto g = SemanticGrid::Create(w, h, res, 1.5, -2.0, cls, cells, objects);
    ASSERT_TRUE(g.ok()) << g.status();
    auto l = ComputeLabels(*g);
    ASSERT_TRUE(l.ok());
    const auto props = g->Propositions();
    ASSERT_EQ(l->propositions, props);
    // Brute force in metric coordinates straight from Definition 3.
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        std::set<std::string> want;
        auto near = [&](Cell y, double radius) {
          const double dx = g->CenterX({c, r}) - g->CenterX(y);
          const double dy = g->CenterY({c, r}) - g->CenterY(y);
          return std::sqrt(dx * dx + dy * dy) <= radius + 1e-9;
        };
        for (const auto& k : g->classes()) {
          if (k.reserved != Reserved::kNone) continue;
          for (int i = 0; i < w * h; ++i) {
            if (g->cells()[i] == k.id && near(g->CellOf(i), k.radius)) want.insert(k.name);
          }
        }
        for (const auto& o : g->objects()) {
          for (Cell y : o.cells) {
            if (near(y, o.radius)) want.insert(o.name);
          }
        }
        ASSERT_EQ(LabelAt(*l, *g, {c, r}), want) << "trial " << trial << " cell " << c << "," << r;
      }
    }
  }
}

// Large sparse maps with radii up to 20 cells, blobs at the map border and an object whose
// cells repeat; checked against stamping a disk around every seed in metric coordinates.
TEST(LabelsTest, LargeSparseMapsMatchDiskStamping) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 6; ++trial) {
    const int w = 150 + static_cast<int>(rng() % 200), h = 100 + static_cast<int>(rng() % 200);
    const double res = 0.5;
    std::vector<SemanticClass> cls = {{0, "free", true, 0, Reserved::kNone}};
    for (int k = 0; k < 3; ++k) {
      cls.push_back({1 + k, "c" + std::to_string(k), false,
                     res * static_cast<double>(1 + rng() % 40) / 2, Reserved::kNone});
    }
    std::vector<std::int32_t> cells(static_cast<std::size_t>(w) * h, 0);
    for (int k = 0; k < 3; ++k) {
      // A few small blobs per class, some at the map border.
      for (int b = 0; b < 1 + static_cast<int>(rng() % 6); ++b) {
        const int c0 = static_cast<int>(rng() % w), r0 = static_cast<int>(rng() % h);
        for (int dr = 0; dr < 3; ++dr)
          for (int dc = 0; dc < 4; ++dc)
            if (c0 + dc < w && r0 + dr < h)
              cells[static_cast<std::size_t>(r0 + dr) * w + c0 + dc] = 1 + k;
      }
    }
    ObjectInstance obj{"target", {{0, 0}, {w - 1, h - 1}, {w / 2, h / 2}, {w / 2, h / 2}}, 3.2};
    auto g = SemanticGrid::Create(w, h, res, 0, 0, cls, cells, {obj});
    ASSERT_TRUE(g.ok()) << g.status();
    auto l = ComputeLabels(*g);
    ASSERT_TRUE(l.ok());
    std::vector<std::set<std::string>> want(static_cast<std::size_t>(w) * h);
    auto stamp = [&](Cell y, double radius, const std::string& name) {
      const int reach = static_cast<int>(radius / res) + 1;
      for (int dr = -reach; dr <= reach; ++dr)
        for (int dc = -reach; dc <= reach; ++dc) {
          const Cell x{y.col + dc, y.row + dr};
          if (!g->InBounds(x)) continue;
          if (res * std::sqrt(dc * dc + dr * dr) <= radius + 1e-9) {
            want[static_cast<std::size_t>(g->Index(x))].insert(name);
          }
        }
    };
    for (int i = 0; i < w * h; ++i) {
      if (cells[i] != 0) stamp(g->CellOf(i), cls[cells[i]].radius, cls[cells[i]].name);
    }
    for (Cell c : obj.cells) stamp(c, obj.radius, obj.name);
    for (int i = 0; i < w * h; ++i) {
      ASSERT_EQ(LabelAt(*l, *g, g->CellOf(i)), want[i]) << "trial " << trial << " cell " << i;
    }
  }
}

// Brute-force Definition 3 by stamping a disc (metric distance between cell centres) around
// every cell of every proposition: want[cell] = sorted proposition indices.
std::vector<std::vector<std::uint32_t>> BruteForceLabels(const SemanticGrid& g) {
  std::vector<std::vector<std::uint32_t>> want(static_cast<std::size_t>(g.num_cells()));
  auto stamp = [&](std::uint32_t p, Cell y, double radius) {
    const int reach = static_cast<int>(radius / g.resolution()) + 1;
    for (int dr = -reach; dr <= reach; ++dr) {
      for (int dc = -reach; dc <= reach; ++dc) {
        const Cell x{y.col + dc, y.row + dr};
        if (!g.InBounds(x)) continue;
        const double dx = g.CenterX(x) - g.CenterX(y), dy = g.CenterY(x) - g.CenterY(y);
        if (std::sqrt(dx * dx + dy * dy) > radius + 1e-9) continue;
        auto& set = want[static_cast<std::size_t>(g.Index(x))];
        if (set.empty() || set.back() != p) set.push_back(p);
      }
    }
  };
  std::uint32_t p = 0;
  for (const auto& k : g.classes()) {
    if (k.reserved != Reserved::kNone) continue;
    for (std::int64_t i = 0; i < g.num_cells(); ++i) {
      if (g.cells()[static_cast<std::size_t>(i)] == k.id) stamp(p, g.CellOf(i), k.radius);
    }
    ++p;
  }
  for (const auto& o : g.objects()) {
    for (Cell y : o.cells) stamp(p, y, o.radius);
    ++p;
  }
  return want;
}

void ExpectLabelsMatchBruteForce(const SemanticGrid& g, const std::string& what) {
  auto l = ComputeLabels(g);
  ASSERT_TRUE(l.ok()) << l.status();
  ASSERT_EQ(l->propositions, g.Propositions());
  const auto want = BruteForceLabels(g);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    ASSERT_EQ(l->label_sets[l->cell_label[static_cast<std::size_t>(i)]],
              want[static_cast<std::size_t>(i)])
        << what << " cell " << i;
  }
  // Distinct sets, each used by some cell (label 0 = {} possibly unused).
  ASSERT_TRUE(l->label_sets[0].empty()) << what;
  std::set<std::vector<std::uint32_t>> distinct(l->label_sets.begin(), l->label_sets.end());
  EXPECT_EQ(distinct.size(), l->label_sets.size()) << what;
  std::vector<int> used(l->label_sets.size(), 0);
  for (auto id : l->cell_label) used[id] = 1;
  for (std::size_t k = 1; k < used.size(); ++k) EXPECT_TRUE(used[k]) << what << " set " << k;
}

// Random maps with blobs, noise and clustered objects; radii from 0 to 25 cells in thirds of the
// resolution; some maps have more than 64 propositions (several mask words). Small radii take
// the stamping plan, large radii around busy boundaries the windowed EDT.
TEST(LabelsTest, StampingEdtAndManyPropositionsMatchBruteForce) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 70), h = 1 + static_cast<int>(rng() % 70);
    const double res = std::vector<double>{0.1, 0.25, 0.5, 1.0}[rng() % 4];
    std::vector<SemanticClass> cls = {{0, "free", true, 0, Reserved::kNone},
                                      {1, "null", false, 0, Reserved::kNone}};
    const int nclasses =
        trial % 4 == 0 ? 60 + static_cast<int>(rng() % 40) : 1 + static_cast<int>(rng() % 6);
    for (int k = 0; k < nclasses; ++k) {
      cls.push_back({10 + k, "c" + std::to_string(k), false,
                     res * static_cast<double>(rng() % 76) / 3, Reserved::kNone});
    }
    std::vector<std::int32_t> cells(static_cast<std::size_t>(w) * h, 0);
    for (int b = 0; b < static_cast<int>(rng() % 30); ++b) {
      const std::int32_t id = cls[rng() % cls.size()].id;
      const int c0 = static_cast<int>(rng() % w), r0 = static_cast<int>(rng() % h);
      const int bw = 1 + static_cast<int>(rng() % 20), bh = 1 + static_cast<int>(rng() % 20);
      for (int r = r0; r < std::min(h, r0 + bh); ++r)
        for (int c = c0; c < std::min(w, c0 + bw); ++c)
          cells[static_cast<std::size_t>(r) * w + c] = id;
    }
    for (auto& c : cells)
      if (rng() % 25 == 0) c = cls[rng() % cls.size()].id;
    std::vector<ObjectInstance> objects;
    const int nobj = static_cast<int>(rng() % (trial % 3 == 0 ? 20 : 4));
    for (int k = 0; k < nobj; ++k) {
      ObjectInstance o{"o" + std::to_string(k), {}, res * static_cast<double>(rng() % 40) / 3};
      const int c0 = static_cast<int>(rng() % w), r0 = static_cast<int>(rng() % h);
      for (int j = 0; j < static_cast<int>(rng() % 40); ++j) {  // duplicates allowed
        o.cells.push_back({std::min(w - 1, c0 + static_cast<int>(rng() % 8)),
                           std::min(h - 1, r0 + static_cast<int>(rng() % 8))});
      }
      objects.push_back(o);
    }
    auto g = SemanticGrid::Create(w, h, res, -0.7, 3.1, cls, cells, objects);
    ASSERT_TRUE(g.ok()) << g.status();
    ExpectLabelsMatchBruteForce(*g, "trial " + std::to_string(trial));
  }
}

// Two dense clusters in opposite corners of a large map with a 30-cell radius: the cheapest plan
// transforms only the tiles near the clusters. A third cluster is an object instance.
TEST(LabelsTest, TiledEdtPlanMatchesBruteForce) {
  const int w = 400, h = 400;
  const double res = 0.5, radius = 15.1;  // 30.2 cells
  std::vector<SemanticClass> cls = {{0, "free", true, 0, Reserved::kNone},
                                    {1, "shelf", false, radius, Reserved::kNone}};
  std::vector<std::int32_t> cells(static_cast<std::size_t>(w) * h, 0);
  ObjectInstance obj{"crate", {}, radius};
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 30; ++c) {
      if ((r + c) % 2) continue;
      cells[static_cast<std::size_t>(5 + r) * w + 5 + c] = 1;
      cells[static_cast<std::size_t>(365 + r) * w + 365 + c] = 1;
      obj.cells.push_back({365 + c, 5 + r});
    }
  }
  auto g = SemanticGrid::Create(w, h, res, 0, 0, cls, cells, {obj});
  ASSERT_TRUE(g.ok()) << g.status();
  ExpectLabelsMatchBruteForce(*g, "tiled");
}

std::vector<std::uint8_t> BruteForceSafe(const SemanticGrid& g, double margin) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(g.num_cells()), 0);
  const int reach = static_cast<int>(std::ceil(margin / g.resolution())) + 1;
  for (int r = 0; r < g.height(); ++r) {
    for (int c = 0; c < g.width(); ++c) {
      bool safe = g.Traversable({c, r});
      for (int dr = -reach; dr <= reach && safe; ++dr) {
        for (int dc = -reach; dc <= reach && safe; ++dc) {
          const double d = g.resolution() * std::sqrt(dc * dc + dr * dr);
          if (d > margin + 1e-9) continue;
          const Cell y{c + dc, r + dr};
          // Outside the map is unknown, hence not traversable.
          if (!g.InBounds(y) || !g.Traversable(y)) safe = false;
        }
      }
      out[static_cast<std::size_t>(g.Index({c, r}))] = safe;
    }
  }
  return out;
}

TEST(SafetyTest, MatchesBruteForceOnRandomMaps) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 25), h = 1 + static_cast<int>(rng() % 25);
    std::vector<std::string> art(static_cast<std::size_t>(h), std::string(w, '.'));
    const auto obstacle_pct = rng() % 30;
    for (auto& row : art)
      for (auto& ch : row)
        if (rng() % 100 < obstacle_pct) ch = rng() % 2 ? '#' : 'b';
    const double res = trial % 2 ? 0.5 : 0.1;
    auto g = GridFromArt(art, res, 1.0);
    const double margin = res * static_cast<double>(rng() % 10) / 3;
    EXPECT_EQ(ComputeSafeCells(g, margin), BruteForceSafe(g, margin))
        << "trial " << trial << " margin " << margin;
  }
}

TEST(SafetyTest, MarginZeroIsTraversableAndBadMarginsFailClosed) {
  auto g = GridFromArt({"..#", "...", "a.."});
  auto safe0 = ComputeSafeCells(g, 0);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    EXPECT_EQ(safe0[static_cast<std::size_t>(i)], g.Traversable(g.CellOf(i)) ? 1 : 0);
  }
  // Margin 1 cell: the border ring is unsafe (outside = not traversable); the centre is safe,
  // as both obstacles are sqrt(2) cells away; margin 1.5 reaches them.
  auto safe1 = ComputeSafeCells(g, 1.0);
  EXPECT_EQ(std::count(safe1.begin(), safe1.end(), 1), 1);
  EXPECT_EQ(safe1[static_cast<std::size_t>(g.Index({1, 1}))], 1);
  auto safe15 = ComputeSafeCells(g, 1.5);
  EXPECT_EQ(std::count(safe15.begin(), safe15.end(), 1), 0);
  for (double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_FALSE(ValidateSafetyMargin(bad).ok());
    auto s = ComputeSafeCells(g, bad);
    EXPECT_EQ(std::count(s.begin(), s.end(), 1), 0);
  }
  EXPECT_TRUE(ValidateSafetyMargin(0).ok());
  // An open 5x5 room with margin 1: only the inner 3x3 is safe (outside = not traversable).
  auto room = GridFromArt({".....", ".....", ".....", ".....", "....."});
  auto s = ComputeSafeCells(room, 1.0);
  EXPECT_EQ(std::count(s.begin(), s.end(), 1), 9);
  EXPECT_EQ(s[static_cast<std::size_t>(room.Index({1, 1}))], 1);
  EXPECT_EQ(s[static_cast<std::size_t>(room.Index({0, 2}))], 0);
}

}  // namespace
}  // namespace ltlcg::map
