// ROS map_server import: PGM/PPM parsing, thresholds, negate, modes, the row flip, the semantic
// layer, and errors. Images are written by the test (in memory, and on disk for LoadMapFile).
#include <filesystem>
#include <fstream>
#include <map>

#include "core/map/class_table.h"
#include "core/map/load.h"
#include "core/map/pnm.h"
#include "core/map/ros_map.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ltlcg::map {
namespace {

using ::testing::HasSubstr;

// P5 8-bit, rows given top first (file order).
std::string Pgm(int w, int h, const std::vector<int>& px, int maxval = 255, bool ascii = false) {
  std::string s = std::string(ascii ? "P2" : "P5") + "\n# written by the test\n" +
                  std::to_string(w) + " " + std::to_string(h) + "\n" + std::to_string(maxval) +
                  "\n";
  for (int v : px) {
    if (ascii) {
      s += std::to_string(v) + " ";
    } else if (maxval > 255) {
      s += static_cast<char>(v >> 8);
      s += static_cast<char>(v & 255);
    } else {
      s += static_cast<char>(v);
    }
  }
  return s;
}

std::string Ppm(int w, int h, const std::vector<Rgb>& px) {
  std::string s = "P6\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (const Rgb& c : px) s.append(reinterpret_cast<const char*>(c.data()), 3);
  return s;
}

FileReader Files(std::map<std::string, std::string> files) {
  return [files](const std::string& name) -> absl::StatusOr<std::string> {
    auto it = files.find(name);
    if (it == files.end()) return absl::NotFoundError(name + ": no such file");
    return it->second;
  };
}

std::string ClassName(const SemanticGrid& g, Cell c) { return g.ClassById(g.ClassIdAt(c)).name; }

TEST(PnmTest, ParsesAllVariantsAndRejectsBadHeaders) {
  auto p5 = ParsePnm(Pgm(2, 1, {7, 200}), 100);
  ASSERT_TRUE(p5.ok()) << p5.status();
  EXPECT_EQ(p5->at(1, 0), 200);
  auto p2 = ParsePnm(Pgm(2, 2, {1, 2, 3, 4}, 255, true), 100);
  ASSERT_TRUE(p2.ok()) << p2.status();
  EXPECT_EQ(p2->at(0, 1), 3);
  auto p16 = ParsePnm(Pgm(1, 1, {40000}, 65535), 100);
  ASSERT_TRUE(p16.ok()) << p16.status();
  EXPECT_EQ(p16->at(0, 0), 40000);
  auto p6 = ParsePnm(Ppm(1, 1, {{1, 2, 3}}), 100);
  ASSERT_TRUE(p6.ok());
  EXPECT_EQ(p6->channels, 3);
  EXPECT_EQ(p6->at(0, 0, 2), 3);

  EXPECT_THAT(ParsePnm("\x89PNG....", 100).status().message(), HasSubstr("not a PGM/PPM"));
  EXPECT_THAT(ParsePnm("P5\n2 x\n255\n", 100).status().message(), HasSubstr("expected height"));
  EXPECT_THAT(ParsePnm("P5\n2 2\n", 100).status().message(), HasSubstr("truncated"));
  EXPECT_THAT(ParsePnm("P5\n0 2\n255\n", 100).status().message(), HasSubstr("> 0"));
  EXPECT_THAT(ParsePnm("P5\n2 2\n0\n", 100).status().message(), HasSubstr("maxval"));
  EXPECT_THAT(ParsePnm("P5\n2 2\n70000\n", 100).status().message(), HasSubstr("larger"));
  EXPECT_THAT(ParsePnm("P5\n2 2\n255\nabc", 100).status().message(), HasSubstr("truncated"));
  EXPECT_THAT(ParsePnm("P5\n100000 100000\n255\n", 100).status().message(),
              HasSubstr("over the limit"));
  EXPECT_EQ(ParsePnm("P5\n100000 100000\n255\n", 100).status().code(),
            absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(ParsePnm("P5\n99999999999999999999 1\n255\n", 100).status().message(),
              HasSubstr("larger"));
  EXPECT_THAT(ParsePnm("P2\n2 1\n10\n3 11\n", 100).status().message(), HasSubstr("larger"));
  EXPECT_THAT(ParsePnm("P5\n1 1\n200\n\xff", 100).status().message(), HasSubstr("exceeds maxval"));
}

constexpr const char* kYaml =
    "image: map.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

TEST(RosMapTest, ThresholdsAndRowFlip) {
  // Top row: black (occupied), mid grey (unknown), white (free); bottom row: white, 254, 0.
  // occ = 1 - v/255: 0 -> 1.0 occupied; 128 -> 0.498 unknown; 255 -> 0 free; 254 -> 0.0039.
  auto g = ParseRosMap(kYaml, Files({{"map.pgm", Pgm(3, 2, {0, 128, 255, 255, 254, 0})}}));
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_EQ(g->width(), 3);
  EXPECT_EQ(g->height(), 2);
  EXPECT_EQ(g->origin_x(), -1.0);
  EXPECT_EQ(g->origin_y(), 2.0);
  EXPECT_EQ(g->resolution(), 0.5);
  // Image row 0 (top) is grid row 1.
  EXPECT_EQ(ClassName(*g, {0, 1}), "null");
  EXPECT_EQ(ClassName(*g, {1, 1}), "unknown");
  EXPECT_EQ(ClassName(*g, {2, 1}), "free");
  EXPECT_EQ(ClassName(*g, {0, 0}), "free");
  EXPECT_EQ(ClassName(*g, {1, 0}), "free");
  EXPECT_EQ(ClassName(*g, {2, 0}), "null");
  EXPECT_TRUE(g->Traversable({0, 0}));
  EXPECT_FALSE(g->Traversable({1, 1}));
  EXPECT_TRUE(g->Propositions().empty());
  // The world point at the bottom-left corner is the flipped bottom-left pixel.
  EXPECT_EQ(*g->CellAt(-0.9, 2.1), (Cell{0, 0}));
}

TEST(RosMapTest, ThresholdBoundariesNegateAndModes) {
  // occ = 1 - v/255. v = 89 -> 0.651 > 0.65 occupied; v = 90 -> 0.647 unknown;
  // v = 205 -> 0.196 (not < 0.196) unknown; v = 206 -> 0.192 free.
  auto g = ParseRosMap(kYaml, Files({{"map.pgm", Pgm(4, 1, {89, 90, 205, 206})}}));
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_EQ(ClassName(*g, {0, 0}), "null");
  EXPECT_EQ(ClassName(*g, {1, 0}), "unknown");
  EXPECT_EQ(ClassName(*g, {2, 0}), "unknown");
  EXPECT_EQ(ClassName(*g, {3, 0}), "free");
  // negate: occ = v/255.
  auto neg = ParseRosMap("image: map.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n",
                         Files({{"map.pgm", Pgm(2, 1, {0, 255})}}));
  ASSERT_TRUE(neg.ok()) << neg.status();
  EXPECT_EQ(ClassName(*neg, {0, 0}), "free");
  EXPECT_EQ(ClassName(*neg, {1, 0}), "null");
  // 16-bit: normalised by maxval.
  auto wide = ParseRosMap(kYaml, Files({{"map.pgm", Pgm(2, 1, {0, 65535}, 65535)}}));
  ASSERT_TRUE(wide.ok()) << wide.status();
  EXPECT_EQ(ClassName(*wide, {0, 0}), "null");
  EXPECT_EQ(ClassName(*wide, {1, 0}), "free");
  // raw: values are OccupancyGrid cells (0 free, 100 occupied, > 100 unknown).
  auto raw = ParseRosMap(std::string("image: map.pgm\nresolution: 1\norigin: [0, 0, 0]\n"
                                     "mode: raw\n"),
                         Files({{"map.pgm", Pgm(4, 1, {0, 100, 50, 255})}}));
  ASSERT_TRUE(raw.ok()) << raw.status();
  EXPECT_EQ(ClassName(*raw, {0, 0}), "free");
  EXPECT_EQ(ClassName(*raw, {1, 0}), "null");
  EXPECT_EQ(ClassName(*raw, {2, 0}), "unknown");
  EXPECT_EQ(ClassName(*raw, {3, 0}), "unknown");
  // scale classifies like trinary.
  auto scale = ParseRosMap(std::string(kYaml) + "mode: scale\n",
                           Files({{"map.pgm", Pgm(4, 1, {89, 90, 205, 206})}}));
  ASSERT_TRUE(scale.ok()) << scale.status();
  EXPECT_EQ(ClassName(*scale, {1, 0}), "unknown");
  EXPECT_EQ(ClassName(*scale, {3, 0}), "free");
  // Colour occupancy images are averaged over channels, as map_server does.
  auto rgb = ParseRosMap("image: map.ppm\nresolution: 1\norigin: [0, 0, 0]\n",
                         Files({{"map.ppm", Ppm(2, 1, {{255, 255, 255}, {0, 0, 30}})}}));
  ASSERT_TRUE(rgb.ok()) << rgb.status();
  EXPECT_EQ(ClassName(*rgb, {0, 0}), "free");
  EXPECT_EQ(ClassName(*rgb, {1, 0}), "null");
}

TEST(RosMapTest, SemanticLayerWithIdsAndColours) {
  const std::string classes =
      "classes:\n"
      "  - {id: 0, name: free}\n"
      "  - {id: 5, name: chair, radius: 1.0, color: [255, 0, 0]}\n"
      "  - {id: 7, name: carpet, traversable: true, color: [0, 0, 250]}\n"
      "  - {id: 9, name: unknown, color: [0, 0, 0]}\n"
      "color_tolerance: 10\n";
  const std::string pgm = Pgm(3, 1, {255, 255, 0});
  // Ids: chair over free space, carpet, and "free" (reserved: keep occupancy, here NULL).
  auto g = ParseRosMap(
      std::string(kYaml) + "semantic_image: ids.pgm\nsemantic_classes: c.yaml\n",
      Files({{"map.pgm", pgm}, {"ids.pgm", Pgm(3, 1, {5, 7, 0})}, {"c.yaml", classes}}));
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_EQ(ClassName(*g, {0, 0}), "chair");
  EXPECT_FALSE(g->Traversable({0, 0}));
  EXPECT_EQ(ClassName(*g, {1, 0}), "carpet");
  EXPECT_TRUE(g->Traversable({1, 0}));
  EXPECT_EQ(ClassName(*g, {2, 0}), "null");
  EXPECT_EQ(g->ClassById(5).radius, 1.0);
  EXPECT_EQ(g->ClassById(7).radius, 0.75);     // default 1.5 x resolution
  EXPECT_EQ(g->ClassById(9).name, "unknown");  // the table's id for the reserved class
  EXPECT_THAT(g->Propositions(), ::testing::ElementsAre("chair", "carpet"));

  // Colours: exact red, near-blue (distance 5 <= tolerance 10), black -> reserved unknown.
  auto c = ParseRosMap(std::string(kYaml) + "semantic_image: s.ppm\nsemantic_classes: c.yaml\n",
                       Files({{"map.pgm", pgm},
                              {"s.ppm", Ppm(3, 1, {{255, 0, 0}, {0, 3, 254}, {0, 0, 0}})},
                              {"c.yaml", classes}}));
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(ClassName(*c, {0, 0}), "chair");
  EXPECT_EQ(ClassName(*c, {1, 0}), "carpet");
  EXPECT_EQ(ClassName(*c, {2, 0}), "null");

  // Inline class table; an unmatched colour and an unknown id are errors.
  auto far = ParseRosMap(std::string(kYaml) + "semantic_image: s.ppm\nsemantic_classes: c.yaml\n",
                         Files({{"map.pgm", pgm},
                                {"s.ppm", Ppm(3, 1, {{255, 0, 0}, {0, 100, 100}, {0, 0, 0}})},
                                {"c.yaml", classes}}));
  EXPECT_THAT(far.status().message(), HasSubstr("matches no palette entry"));
  auto bad_id = ParseRosMap(
      std::string(kYaml) + "semantic_image: ids.pgm\nsemantic_classes:\n  - {id: 5, name: chair}\n",
      Files({{"map.pgm", pgm}, {"ids.pgm", Pgm(3, 1, {5, 6, 5})}}));
  EXPECT_THAT(bad_id.status().message(), HasSubstr("value 6 is not a class id"));
  auto size =
      ParseRosMap(std::string(kYaml) + "semantic_image: ids.pgm\nsemantic_classes: c.yaml\n",
                  Files({{"map.pgm", pgm}, {"ids.pgm", Pgm(2, 1, {5, 5})}, {"c.yaml", classes}}));
  EXPECT_THAT(size.status().message(), HasSubstr("semantic image is 2 x 1"));
}

TEST(RosMapTest, YamlErrors) {
  const auto files = Files({{"map.pgm", Pgm(1, 1, {255})}});
  auto err = [&](const std::string& yaml) {
    auto g = ParseRosMap(yaml, files);
    EXPECT_FALSE(g.ok()) << yaml;
    return std::string(g.status().message());
  };
  EXPECT_THAT(err("resolution: 1\norigin: [0,0,0]\n"), HasSubstr("image: missing"));
  EXPECT_THAT(err("image: map.pgm\norigin: [0,0,0]\n"), HasSubstr("resolution: missing"));
  EXPECT_THAT(err("image: map.pgm\nresolution: .nan\norigin: [0,0,0]\n"), HasSubstr("resolution"));
  EXPECT_THAT(err("image: map.pgm\nresolution: -1\norigin: [0,0,0]\n"), HasSubstr("positive"));
  EXPECT_THAT(err("image: map.pgm\nresolution: 1\n"), HasSubstr("origin: missing"));
  EXPECT_THAT(err("image: map.pgm\nresolution: 1\norigin: [0,0]\n"), HasSubstr("[x, y, yaw]"));
  EXPECT_THAT(err("image: map.pgm\nresolution: 1\norigin: [0,0,0.3]\n"), HasSubstr("rotated"));
  EXPECT_THAT(err("image: map.pgm\nresolution: 1\norigin: [0,0,0]\nmode: fancy\n"),
              HasSubstr("mode"));
  EXPECT_THAT(err("image: map.pgm\nresolution: 1\norigin: [0,0,0]\nfree_thresh: 0.9\n"),
              HasSubstr("free_thresh <= occupied_thresh"));
  EXPECT_THAT(err("image: map.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 2\n"),
              HasSubstr("negate"));
  EXPECT_THAT(err("image: other.pgm\nresolution: 1\norigin: [0,0,0]\n"), HasSubstr("no such file"));
  EXPECT_THAT(err("image: map.pgm\nresolution: 1\norigin: [0,0,0]\nsemantic_image: x.pgm\n"),
              HasSubstr("semantic_classes: required"));
  EXPECT_THAT(err("image: [map.pgm\n"), HasSubstr("invalid YAML"));
  EXPECT_THAT(err("- a\n- b\n"), HasSubstr("expected a map"));
}

TEST(ClassTableTest, ParsesAndChecks) {
  auto t = ParseClassTableYaml("- {id: 1, name: tv, color: [1, 2, 3]}\n- {id: 2, name: sofa}\n");
  ASSERT_TRUE(t.ok()) << t.status();
  ASSERT_EQ(t->specs.size(), 2u);
  EXPECT_EQ(t->Palette().size(), 1u);
  EXPECT_FALSE(t->specs[1].radius.has_value());
  EXPECT_EQ(t->Resolve(0.2)[1].radius, 0.2 * 1.5);
  EXPECT_THAT(ParseClassTableYaml("- {id: 1, name: a}\n- {id: 1, name: b}\n").status().message(),
              HasSubstr("duplicate id 1"));
  EXPECT_THAT(ParseClassTableYaml("- {id: 1, name: a}\n- {id: 2, name: A}\n").status().message(),
              HasSubstr("duplicate name"));
  EXPECT_THAT(ParseClassTableYaml("- {id: x, name: a}\n").status().message(), HasSubstr(".id"));
  EXPECT_THAT(ParseClassTableYaml("- {id: 1}\n").status().message(), HasSubstr(".name"));
  EXPECT_THAT(ParseClassTableYaml("- {id: 1, name: a, color: [1, 2, 300]}\n").status().message(),
              HasSubstr("0..255"));
  EXPECT_THAT(ParseClassTableYaml("- {id: 1, name: a, radius: -1}\n").status().message(),
              HasSubstr("radius"));
  EXPECT_THAT(ParseClassTableYaml("classes: 3\n").status().message(), HasSubstr("list"));
  // Colour matching: exact first, else nearest within tolerance, ties to the earlier entry.
  std::vector<PaletteEntry> pal = {{{10, 0, 0}, 1}, {{0, 10, 0}, 2}, {{5, 5, 0}, 3}};
  EXPECT_EQ(MatchColor(pal, {5, 5, 0}, 0), 3);
  EXPECT_EQ(MatchColor(pal, {6, 5, 0}, 0), std::nullopt);
  EXPECT_EQ(MatchColor(pal, {6, 5, 0}, 2), 3);
  EXPECT_EQ(MatchColor(pal, {10, 10, 0}, 6), std::nullopt);  // 1, 2 at 10, 3 at 7.07 > 6
  EXPECT_EQ(MatchColor(pal, {10, 10, 0}, 7.1), 3);
  EXPECT_EQ(MatchColor(pal, {5, 0, 0}, 5), 1);  // tie between 1 (5) and 3 (5): earlier
}

TEST(RosMapTest, LoadMapFileResolvesPathsNextToTheYaml) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ltlcg_ros_map_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "map.pgm", std::ios::binary) << Pgm(2, 2, {0, 255, 255, 255});
  std::ofstream(dir / "office.yaml") << kYaml;
  auto g = LoadMapFile((dir / "office.yaml").string());
  ASSERT_TRUE(g.ok()) << g.status();
  EXPECT_EQ(ClassName(*g, {0, 1}), "null");
  EXPECT_EQ(LoadMapFile((dir / "missing.yaml").string()).status().code(),
            absl::StatusCode::kNotFound);
  EXPECT_THAT(LoadMapFile((dir / "map.pgm").string()).status().message(),
              HasSubstr("unknown map format"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ltlcg::map
