// The PNG renderer: a valid PNG (signature, IHDR size, CRCs, zlib stream), pixels where the
// map, the label regions, the path and the markers put them, and the errors it shares with SVG.
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "client/render/colours.h"
#include "client/render/png_render.h"
#include "gtest/gtest.h"

namespace ltlcg::render {
namespace {

std::uint32_t Be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

// Decodes what RenderPng writes (8-bit RGB, filter 0 rows), checking every chunk's CRC.
struct Image {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  Rgb At(int x, int y) const {
    const std::uint8_t* p = &rgb[(std::size_t(y) * w + x) * 3];
    return {p[0], p[1], p[2]};
  }
};
Image Decode(const std::string& png) {
  Image img;
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t len = Be32(png, at);
    const std::string type = png.substr(at + 4, 4);
    const std::string body = png.substr(at + 4, 4 + len);
    EXPECT_EQ(Be32(png, at + 8 + len),
              crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size()))
        << type;
    if (type == "IHDR") {
      img.w = static_cast<int>(Be32(png, at + 8));
      img.h = static_cast<int>(Be32(png, at + 12));
      EXPECT_EQ(png[at + 16], 8);  // bit depth
      EXPECT_EQ(png[at + 17], 2);  // RGB
    } else if (type == "IDAT") {
      idat += png.substr(at + 8, len);
    }
    at += 12 + len;
  }
  uLongf raw_size = uLongf(img.w * 3 + 1) * img.h;
  std::vector<std::uint8_t> raw(raw_size);
  EXPECT_EQ(
      uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()),
      Z_OK);
  for (int y = 0; y < img.h; ++y) {
    EXPECT_EQ(raw[std::size_t(y) * (img.w * 3 + 1)], 0);  // filter type
    img.rgb.insert(img.rgb.end(), raw.begin() + y * (img.w * 3 + 1) + 1,
                   raw.begin() + (y + 1) * (img.w * 3 + 1));
  }
  return img;
}

bool Same(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// 6 x 4, 1 m cells: free, a null (occupied, no proposition) column at col 3 rows 0..2, and a
// radius-0 "sink" object at (5,3).
map::SemanticGrid TestGrid() {
  std::vector<std::int32_t> cells(24, 0);
  for (int r = 0; r < 3; ++r) cells[r * 6 + 3] = 1;
  auto g = map::SemanticGrid::Create(6, 4, 1.0, 0, 0,
                                     {{0, "free", true, 0, {}}, {1, "null", false, 0, {}}}, cells,
                                     {{"sink", {{5, 3}}, 0}});
  EXPECT_TRUE(g.ok()) << g.status();
  return *g;
}

TEST(PngRender, PixelsFollowTheMapTheLabelsAndThePlan) {
  const map::SemanticGrid g = TestGrid();
  PlanOverlay plan;
  plan.cells = {{0, 0}, {1, 1}, {2, 2}, {2, 3}, {3, 3}, {4, 3}, {5, 3}};
  RenderOptions options;
  options.pixels_per_cell = 10;
  auto png = RenderPng(g, &plan, options);
  ASSERT_TRUE(png.ok()) << png.status();
  const Image img = Decode(*png);
  ASSERT_EQ(img.w, 60);
  ASSERT_EQ(img.h, 40);
  // Rows are flipped: cell (col, row) is x in [10 col, 10 col + 10), y in [30 - 10 row, 40 - 10
  // row).
  EXPECT_TRUE(Same(img.At(5, 12), {0xff, 0xff, 0xff}));   // free cell (0,2), off the path
  EXPECT_TRUE(Same(img.At(35, 35), {0x40, 0x40, 0x40}));  // null cell (3,0)
  EXPECT_TRUE(Same(img.At(5, 35), {0x2c, 0xa0, 0x2c}));   // start disc on (0,0)
  EXPECT_TRUE(Same(img.At(55, 5), {0xd6, 0x27, 0x28}));   // goal disc on (5,3)
  EXPECT_TRUE(Same(img.At(25, 15), {0x1f, 0x1f, 0x1f}));  // the path through (2,2)
  // Without a plan, the sink's label region (its own cell, radius 0) blends its colour into
  // the free cell's white; the cell beside it stays white.
  auto bare = RenderPng(g, nullptr, options);
  ASSERT_TRUE(bare.ok()) << bare.status();
  const Image map_only = Decode(*bare);
  // The map's only proposition is sink (null is reserved): palette colour 3, 0x76b7b2, at
  // 30 % over white.
  EXPECT_EQ(Hex(PaletteColour(3)), "#76b7b2");
  EXPECT_EQ(Hex(map_only.At(55, 5)), Hex({214, 233, 232}));
  EXPECT_EQ(Hex(map_only.At(45, 5)), "#ffffff");
}

TEST(PngRender, SharesTheSvgRenderersErrors) {
  PlanOverlay outside;
  outside.cells = {{0, 0}, {6, 0}};
  auto bad = RenderPng(TestGrid(), &outside);
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  RenderOptions unknown;
  unknown.propositions = {"tv"};
  EXPECT_EQ(RenderPng(TestGrid(), nullptr, unknown).status().code(),
            absl::StatusCode::kInvalidArgument);
  RenderOptions huge;
  huge.pixels_per_cell = 4000;
  EXPECT_EQ(RenderPng(TestGrid(), nullptr, huge).status().code(),
            absl::StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace ltlcg::render
