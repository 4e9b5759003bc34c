// Projection rules 1-4, OctoMap .bt/.ot import (files written with OctoMap's own API), corrupt
// octree files, and point-cloud fusion into the semantic octree.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/map/load.h"
#include "core/map/octomap_import.h"
#include "core/map/projection.h"
#include "core/map/semantic_octree.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "octomap/ColorOcTree.h"
#include "octomap/OcTree.h"

namespace ltlcg::map {
namespace {

using ::testing::HasSubstr;

std::string ClassName(const SemanticGrid& g, Cell c) { return g.ClassById(g.ClassIdAt(c)).name; }

std::vector<SemanticClass> Table() {
  return {{3, "chair", false, 1.0, Reserved::kNone}, {4, "table", false, 1.0, Reserved::kNone}};
}

VoxelSource FromVoxels(std::vector<Voxel> voxels, double res, double w, double h) {
  VoxelSource src;
  src.resolution = res;
  src.min_x = 0;
  src.min_y = 0;
  src.max_x = w;
  src.max_y = h;
  src.classes = Table();
  src.for_each_voxel = [voxels](const std::function<void(const Voxel&)>& visit) {
    for (const Voxel& v : voxels) visit(v);
  };
  return src;
}

Voxel Free(double x, double z, double size = 1) { return {x, 0.5, z, size, false, false, 0}; }
Voxel Null(double x, double z) { return {x, 0.5, z, 1, true, false, 0}; }
Voxel Labelled(double x, double z, std::int32_t id) { return {x, 0.5, z, 1, true, true, id}; }

TEST(ProjectionTest, RulesOneToFour) {
  ProjectionOptions opt;
  opt.z_ground = 0.0;
  opt.z_ceiling = 3.0;
  auto g = ProjectToGrid(
      FromVoxels(
          {// column 0: nothing observed -> UNKNOWN (rule 1)
           // column 1: observed, all free -> FREE (rule 2)
           Free(1.5, 0.5), Free(1.5, 1.5),
           // column 2: occupied voxels all NULL -> NULL (rule 3)
           Free(2.5, 0.5), Null(2.5, 1.5), Null(2.5, 2.5),
           // column 3: NULL on top, chair below, table highest of the classes -> table
           Labelled(3.5, 0.5, 3), Labelled(3.5, 1.5, 4), Null(3.5, 2.5),
           // column 4: chair above table -> chair (largest z wins, not majority)
           Labelled(4.5, 0.5, 4), Labelled(4.5, 1.5, 4), Labelled(4.5, 2.5, 3),
           // column 5: the chair lies above the band; in the band only free -> FREE
           Free(5.5, 1.5), Labelled(5.5, 3.5, 3),
           // column 6: only voxels outside the band (z = z_ground is outside: strict)
           Labelled(6.5, 0.0, 3), Free(6.5, 3.0), Free(6.5, -1.0)},
          1.0, 7, 1),
      opt);
  ASSERT_TRUE(g.ok()) << g.status();
  ASSERT_EQ(g->width(), 7);
  ASSERT_EQ(g->height(), 1);
  EXPECT_EQ(ClassName(*g, {0, 0}), "unknown");
  EXPECT_EQ(ClassName(*g, {1, 0}), "free");
  EXPECT_EQ(ClassName(*g, {2, 0}), "null");
  EXPECT_EQ(ClassName(*g, {3, 0}), "table");
  EXPECT_EQ(ClassName(*g, {4, 0}), "chair");
  EXPECT_EQ(ClassName(*g, {5, 0}), "free");
  EXPECT_EQ(ClassName(*g, {6, 0}), "unknown");
  EXPECT_TRUE(g->Traversable({1, 0}));
  EXPECT_FALSE(g->Traversable({0, 0}));
  EXPECT_FALSE(g->Traversable({2, 0}));
  EXPECT_THAT(g->Propositions(), ::testing::ElementsAre("chair", "table"));
}

TEST(ProjectionTest, PrunedVoxelsAndCoarserResolution) {
  ProjectionOptions opt;
  opt.z_ground = 0.5;
  opt.z_ceiling = 1.2;
  // A pruned 4 m free leaf over x, y in [0, 4], z in [-1, 3]: its native 1 m voxels have centres
  // z = -0.5, 0.5, 1.5, 2.5, none strictly inside (0.5, 1.2), so the band observes nothing.
  Voxel big{2, 2, 1, 4, false, false, 0};
  auto none = ProjectToGrid(FromVoxels({big}, 1.0, 4, 4), opt);
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_EQ(ClassName(*none, {1, 1}), "unknown");
  opt.z_ceiling = 1.6;  // now the native voxel centred at 1.5 is inside
  auto some = ProjectToGrid(FromVoxels({big}, 1.0, 4, 4), opt);
  ASSERT_TRUE(some.ok());
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(ClassName(*some, {c, r}), "free");
  // Output resolution 2: a single occupied 1 m voxel makes its whole 2 m cell occupied.
  opt.resolution = 2.0;
  auto coarse = ProjectToGrid(FromVoxels({big, {2.5, 0.5, 1.5, 1, true, true, 4}}, 1.0, 4, 4), opt);
  ASSERT_TRUE(coarse.ok()) << coarse.status();
  ASSERT_EQ(coarse->width(), 2);
  EXPECT_EQ(ClassName(*coarse, {1, 0}), "table");
  EXPECT_EQ(ClassName(*coarse, {0, 0}), "free");
  EXPECT_EQ(ClassName(*coarse, {1, 1}), "free");
  // Bad options.
  opt.z_ground = 2;
  EXPECT_FALSE(ProjectToGrid(FromVoxels({}, 1, 1, 1), opt).ok());
  opt = {};
  opt.resolution = std::nan("");
  EXPECT_FALSE(ProjectToGrid(FromVoxels({}, 1, 1, 1), opt).ok());
  MapLimits small;
  small.max_cells = 10;
  EXPECT_THAT(ProjectToGrid(FromVoxels({}, 0.01, 100, 100), {}, small).status().message(),
              HasSubstr("over the limit"));
  EXPECT_EQ(ProjectToGrid(FromVoxels({}, 0.01, 100, 100), {}, small).status().code(),
            absl::StatusCode::kResourceExhausted);
}

// A 2 x 1 column pair: occupied voxel over x in [0, 0.5), free voxel over [0.5, 1) at z 0.75.
octomap::OcTree SmallTree() {
  octomap::OcTree tree(0.5);
  tree.updateNode(octomap::point3d(0.25f, 0.25f, 0.75f), true);
  tree.updateNode(octomap::point3d(0.75f, 0.25f, 0.75f), false);
  return tree;
}

std::string BinaryBytes(octomap::OcTree& tree) {
  std::stringstream s;
  tree.writeBinary(s);
  return s.str();
}

std::string FullBytes(const octomap::AbstractOcTree& tree) {
  std::stringstream s;
  tree.write(s);
  return s.str();
}

TEST(OctomapImportTest, BinaryAndFullOcTreeRoundTrip) {
  octomap::OcTree tree = SmallTree();
  for (const std::string& bytes : {BinaryBytes(tree), FullBytes(tree)}) {
    auto g = ImportOctomap(bytes);
    ASSERT_TRUE(g.ok()) << g.status();
    EXPECT_EQ(g->width(), 2);
    EXPECT_EQ(g->height(), 1);
    EXPECT_DOUBLE_EQ(g->resolution(), 0.5);
    EXPECT_NEAR(g->origin_x(), 0, 1e-6);
    EXPECT_EQ(ClassName(*g, {0, 0}), "null");
    EXPECT_EQ(ClassName(*g, {1, 0}), "free");
  }
  // z band above the voxels: nothing observed.
  OctomapImportOptions high;
  high.projection.z_ground = 1.5;
  high.projection.z_ceiling = 3;
  auto g = ImportOctomap(BinaryBytes(tree), high);
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(ClassName(*g, {0, 0}), "unknown");
}

TEST(OctomapImportTest, ColorOcTreeWithPalette) {
  octomap::ColorOcTree tree(0.5);
  auto put = [&](float x, std::uint8_t r, std::uint8_t gg, std::uint8_t b) {
    tree.updateNode(octomap::point3d(x, 0.25f, 0.75f), true);
    tree.setNodeColor(x, 0.25f, 0.75f, r, gg, b);
  };
  put(0.25f, 255, 0, 0);  // exact chair colour
  put(0.75f, 250, 6, 0);  // near chair (distance 7.8), matched with tolerance 10
  put(1.25f, 0, 255, 0);  // no palette colour: NULL
  put(1.75f, 0, 0, 255);  // the palette's "free": reserved, so NULL
  tree.updateNode(octomap::point3d(2.25f, 0.25f, 0.75f), false);
  OctomapImportOptions opt;
  auto table = ParseClassTableYaml(
      "classes:\n  - {id: 3, name: chair, color: [255, 0, 0]}\n"
      "  - {id: 0, name: free, color: [0, 0, 255]}\ncolor_tolerance: 10\n");
  ASSERT_TRUE(table.ok()) << table.status();
  opt.classes = *table;
  auto g = ImportOctomap(FullBytes(tree), opt);
  ASSERT_TRUE(g.ok()) << g.status();
  ASSERT_EQ(g->width(), 5);
  EXPECT_EQ(ClassName(*g, {0, 0}), "chair");
  EXPECT_EQ(ClassName(*g, {1, 0}), "chair");
  EXPECT_EQ(ClassName(*g, {2, 0}), "null");
  EXPECT_EQ(ClassName(*g, {3, 0}), "null");
  EXPECT_EQ(ClassName(*g, {4, 0}), "free");
  EXPECT_DOUBLE_EQ(g->ClassById(3).radius, 0.75);
  // Exact matching only: the near colour is no longer a chair.
  opt.classes.color_tolerance = 0;
  auto exact = ImportOctomap(FullBytes(tree), opt);
  ASSERT_TRUE(exact.ok());
  EXPECT_EQ(ClassName(*exact, {1, 0}), "null");
}

TEST(OctomapImportTest, LoadMapFileDispatchesOnExtension) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ltlcg_octomap_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  octomap::OcTree tree = SmallTree();
  ASSERT_TRUE(tree.writeBinary((dir / "m.bt").string()));
  ASSERT_TRUE(tree.write((dir / "m.ot").string()));
  for (const char* name : {"m.bt", "m.ot"}) {
    auto g = LoadMapFile((dir / name).string());
    ASSERT_TRUE(g.ok()) << name << ": " << g.status();
    EXPECT_EQ(ClassName(*g, {0, 0}), "null");
  }
  std::filesystem::remove_all(dir);
}

std::string BtHeader(const std::string& size, const std::string& res = "0.1",
                     const std::string& id = "OcTree") {
  return "# Octomap OcTree binary file\n# comment\nid " + id + "\nsize " + size + "\nres " + res +
         "\ndata\n";
}

TEST(OctomapImportTest, CorruptFilesAreErrors) {
  octomap::OcTree tree = SmallTree();
  const std::string bt = BinaryBytes(tree);
  const std::string ot = FullBytes(tree);
  // Every truncation of a valid file is an error (never a crash or a partial map).
  for (const std::string* file : {&bt, &ot}) {
    for (std::size_t n = 0; n < file->size(); ++n) {
      EXPECT_FALSE(ImportOctomap(file->substr(0, n)).ok()) << n;
    }
  }
  EXPECT_THAT(ImportOctomap("hello\n").status().message(), HasSubstr("not an OctoMap file"));
  EXPECT_THAT(ImportOctomap(BtHeader("1", "nan")).status().message(), HasSubstr("resolution"));
  EXPECT_THAT(ImportOctomap(BtHeader("1", "0")).status().message(), HasSubstr("resolution"));
  EXPECT_THAT(ImportOctomap(BtHeader("x")).status().message(), HasSubstr("bad size"));
  EXPECT_THAT(ImportOctomap(BtHeader("0")).status().message(), HasSubstr("empty"));
  EXPECT_THAT(ImportOctomap(BtHeader("3", "0.1", "CountingOcTree") + "\x01\x00").status().message(),
              HasSubstr("unsupported tree type"));
  // A root with one free leaf child is 2 nodes, not 5.
  EXPECT_THAT(ImportOctomap(BtHeader("5") + std::string("\x01\x00", 2)).status().message(),
              HasSubstr("announces 5 nodes, the data holds 2"));
  // Inner nodes nested 20 deep: OctoMap itself would recurse past its 16 levels.
  std::string deep;
  for (int i = 0; i < 20; ++i) deep += std::string("\x03\x00", 2);
  EXPECT_THAT(ImportOctomap(BtHeader("21") + deep).status().message(), HasSubstr("deeper"));
  // Same in the full format: a chain of nodes each with child 0.
  std::string chain;
  for (int i = 0; i < 20; ++i) {
    const float v = 1.0f;
    chain.append(reinterpret_cast<const char*>(&v), 4);
    chain += '\x01';
  }
  EXPECT_THAT(ImportOctomap("# Octomap OcTree file\nid OcTree\nsize 20\nres 0.1\ndata\n" + chain)
                  .status()
                  .message(),
              HasSubstr("deeper"));
  // A NaN occupancy value.
  std::string nan_node(4, '\0');
  const float nan = std::nanf("");
  std::memcpy(nan_node.data(), &nan, 4);
  EXPECT_THAT(
      ImportOctomap("# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n" + nan_node + '\0')
          .status()
          .message(),
      HasSubstr("non-finite"));
  // Random byte flips in the node data: each result is an error or a valid grid.
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    std::string bytes = trial % 2 ? bt : ot;
    const std::size_t start = bytes.find("data\n") + 5;
    bytes[start + rng() % (bytes.size() - start)] = static_cast<char>(rng());
    auto g = ImportOctomap(bytes);
    if (g.ok()) {
      EXPECT_GT(g->num_cells(), 0);
    }
  }
}

TEST(SemanticOctreeTest, WallSeenFromASensor) {
  SemanticOctreeOptions opt;
  opt.resolution = 0.1;
  opt.classes = {{3, "wall", false, 0.0, Reserved::kNone},
                 {4, "door", false, 0.5, Reserved::kNone},
                 {9, "null", false, 0, Reserved::kNone}};
  auto tree = SemanticOctree::Create(opt);
  ASSERT_TRUE(tree.ok()) << tree.status();
  std::vector<LabelledPoint> scan;
  for (int iy = -4; iy <= 4; ++iy) {
    for (int iz = 2; iz <= 9; ++iz) {
      const double y = iy * 0.1 + 0.05, z = iz * 0.1 + 0.05;
      scan.push_back({2.05, y, z, 3});
      if (iy == 4) {
        // The top-left voxels see three door hits against one wall hit: door wins the vote.
        for (int k = 0; k < 3; ++k) scan.push_back({2.05, y, z, 4});
      }
      if (iy == -4 && iz == 2) scan.push_back({2.05, y, z, 9});  // one null hit, outvoted
    }
  }
  ASSERT_TRUE(tree->InsertScan(scan, {0.05, 0.05, 0.55}).ok());
  using S = SemanticOctree::VoxelState;
  EXPECT_EQ(tree->StateAt(1.05, 0.05, 0.55), S::kFree);  // between sensor and wall: carved
  EXPECT_EQ(tree->StateAt(0.55, 0.05, 0.55), S::kFree);
  EXPECT_EQ(tree->StateAt(2.05, 0.05, 0.55), S::kOccupied);
  EXPECT_EQ(tree->StateAt(2.55, 0.05, 0.55), S::kUnknown);  // behind the wall
  EXPECT_EQ(tree->ClassAt(2.05, 0.05, 0.55), 3);
  EXPECT_EQ(tree->ClassAt(2.05, 0.45, 0.55), 4);
  EXPECT_EQ(tree->ClassAt(2.05, -0.35, 0.25), 3);
  EXPECT_EQ(tree->ClassAt(1.05, 0.05, 0.55), std::nullopt);  // free voxel: no class
  auto votes = tree->VotesAt(2.05, 0.45, 0.55);
  ASSERT_EQ(votes.size(), 2u);

  ProjectionOptions popt;
  popt.z_ground = 0.1;
  popt.z_ceiling = 2.0;
  auto g = tree->Project(popt);
  ASSERT_TRUE(g.ok()) << g.status();
  auto at = [&](double x, double y) { return ClassName(*g, *g->CellAt(x, y)); };
  EXPECT_EQ(at(1.05, 0.05), "free");
  EXPECT_EQ(at(2.05, 0.05), "wall");
  EXPECT_EQ(at(2.05, 0.45), "door");

  // A bad scan is rejected whole and changes nothing.
  const std::size_t size_before = tree->octree().size();
  std::vector<LabelledPoint> bad = {{5, 5, 0.5, 3}, {std::nan(""), 0, 0, 3}};
  EXPECT_THAT(tree->InsertScan(bad, {0, 0, 0.5}).message(), HasSubstr("point 1"));
  EXPECT_THAT(tree->InsertScan({{5, 5, 0.5, 77}}, {0, 0, 0.5}).message(),
              HasSubstr("unknown class id 77"));
  EXPECT_THAT(tree->InsertScan({{1e9, 0, 0, 3}}, {0, 0, 0.5}).message(),
              HasSubstr("outside the octree"));
  EXPECT_THAT(tree->InsertScan({{1, 0, 0, 3}}, {0, std::nan(""), 0.5}).message(),
              HasSubstr("sensor origin"));
  EXPECT_EQ(tree->octree().size(), size_before);
  EXPECT_EQ(tree->StateAt(5, 5, 0.5), S::kUnknown);

  // Options are validated.
  ASSERT_TRUE(SemanticOctree::Create({0.1, {}, -1, 10}).ok());
  EXPECT_FALSE(SemanticOctree::Create({std::nan(""), {}, -1, 10}).ok());
  EXPECT_FALSE(
      SemanticOctree::Create(
          {0.1, {{1, "a", false, 0, Reserved::kNone}, {1, "b", false, 0, Reserved::kNone}}, -1, 10})
          .ok());
}

TEST(SemanticOctreeTest, RayCastingBudget) {
  // From (0.05, 0.05, 0.55) to (2.05, 0.05, 0.55) at 10 cm: the first voxel, 20 (+1) boundaries
  // along x, 0 (+1) along y and z: 24 (float rounding may add one).
  const std::int64_t one = RayCastVoxels({{2.05, 0.05, 0.55, 3}}, {0.05, 0.05, 0.55}, 0.1, -1);
  EXPECT_GE(one, 24);
  EXPECT_LE(one, 25);
  // max_range cuts the ray as insertPointCloud does: 1 m, 10 boundaries.
  const std::int64_t cut = RayCastVoxels({{2.05, 0.05, 0.55, 3}}, {0.05, 0.05, 0.55}, 0.1, 1.0);
  EXPECT_GE(cut, 14);
  EXPECT_LE(cut, 15);
  // A non-finite point counts as the longest ray OctoMap can cast, never as nothing.
  EXPECT_GT(RayCastVoxels({{std::nan(""), 0, 0, 3}}, {0, 0, 0}, 0.1, -1), 1000);

  SemanticOctreeOptions opt;
  opt.resolution = 0.1;
  opt.classes = {{3, "wall", false, 0.1, Reserved::kNone}};
  opt.max_ray_voxels_per_scan = 100;
  auto tree = SemanticOctree::Create(opt);
  ASSERT_TRUE(tree.ok()) << tree.status();
  const std::vector<LabelledPoint> four(4, {2.05, 0.05, 0.55, 3});  // about 4 x 24 <= 100
  ASSERT_TRUE(tree->InsertScan(four, {0.05, 0.05, 0.55}).ok());
  const std::size_t size_before = tree->octree().size();
  const std::vector<LabelledPoint> ten(10, {2.05, 0.05, 0.55, 3});  // about 240 > 100
  const absl::Status s = tree->InsertScan(ten, {0.05, 0.05, 0.55});
  EXPECT_EQ(s.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(s.message(), HasSubstr("over the limit of 100"));
  EXPECT_EQ(tree->octree().size(), size_before);
}

TEST(SemanticOctreeTest, EmptyTreeCannotBeProjected) {
  auto tree = SemanticOctree::Create({});
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree->Project({}).status().code(), absl::StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace ltlcg::map
