#include "client/render/png_render.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "absl/strings/str_cat.h"
#include "client/render/colours.h"

namespace ltlcg::render {
namespace {

class Canvas {
 public:
  Canvas(int width, int height)
      : w_(width), h_(height), px_(std::size_t(width) * height * 3, 0xf8) {}
  int width() const { return w_; }
  int height() const { return h_; }
  void Blend(int x, int y, Rgb c, double alpha) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    std::uint8_t* p = &px_[(std::size_t(y) * w_ + x) * 3];
    const std::uint8_t src[3] = {c.r, c.g, c.b};
    for (int k = 0; k < 3; ++k)
      p[k] = static_cast<std::uint8_t>(std::lround(p[k] * (1 - alpha) + src[k] * alpha));
  }
  void FillRect(int x0, int y0, int x1, int y1, Rgb c, double alpha = 1) {
    for (int y = std::max(0, y0); y < std::min(h_, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(w_, x1); ++x) Blend(x, y, c, alpha);
  }
  void Disc(double cx, double cy, double radius, Rgb c) {
    for (int y = int(cy - radius); y <= int(cy + radius) + 1; ++y)
      for (int x = int(cx - radius); x <= int(cx + radius) + 1; ++x)
        if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= radius * radius)
          Blend(x, y, c, 1);
  }
  // A segment of the given width: discs along it, one pixel apart.
  void Line(std::array<double, 2> a, std::array<double, 2> b, double width, Rgb c) {
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const int steps = std::max(1, static_cast<int>(std::ceil(len)));
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      Disc(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), width / 2, c);
    }
  }
  // PNG: signature, IHDR, one IDAT, IEND; rows with filter type 0.
  std::string Encode() const {
    std::vector<std::uint8_t> raw;
    raw.reserve((std::size_t(w_) * 3 + 1) * h_);
    for (int y = 0; y < h_; ++y) {
      raw.push_back(0);
      raw.insert(raw.end(), px_.begin() + std::size_t(y) * w_ * 3,
                 px_.begin() + std::size_t(y + 1) * w_ * 3);
    }
    uLongf packed_size = compressBound(raw.size());
    std::string packed(packed_size, '\0');
    compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, raw.data(), raw.size(), 6);
    packed.resize(packed_size);
    std::string out("\x89PNG\r\n\x1a\n", 8);
    auto be32 = [](std::string& s, std::uint32_t v) {
      for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
    };
    auto chunk = [&](const char* type, const std::string& data) {
      be32(out, static_cast<std::uint32_t>(data.size()));
      std::string body = std::string(type, 4) + data;
      out += body;
      be32(out, static_cast<std::uint32_t>(
                    crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size())));
    };
    std::string ihdr;
    be32(ihdr, w_);
    be32(ihdr, h_);
    ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, filter 0, no interlace
    chunk("IHDR", ihdr);
    chunk("IDAT", packed);
    chunk("IEND", "");
    return out;
  }

 private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

}  // namespace

absl::StatusOr<std::string> RenderPng(const map::SemanticGrid& grid, const PlanOverlay* plan,
                                      const RenderOptions& options) {
  auto overlay = ResolveOverlay(grid, plan, options);
  if (!overlay.ok()) return overlay.status();
  const int w = grid.width(), h = grid.height();
  const int px = std::max(1, static_cast<int>(std::lround(PixelsPerCell(grid, options))));
  if (double(w) * px * double(h) * px > double(1 << 26)) {
    return absl::ResourceExhaustedError(
        absl::StrCat("a ", w * px, "x", h * px, " PNG is over 64 M pixels; lower --scale"));
  }
  Canvas canvas(w * px, h * px);
  std::map<std::int32_t, Rgb> colour;
  for (std::size_t i = 0; i < grid.classes().size(); ++i) {
    colour[grid.classes()[i].id] = ClassColour(grid.classes()[i], i);
  }
  // Cell (col,row) covers x in [col*px, (col+1)*px), y in [(h-row-1)*px, (h-row)*px).
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const int y0 = (h - r - 1) * px;
      canvas.FillRect(c * px, y0, (c + 1) * px, y0 + px, colour[grid.ClassIdAt({c, r})]);
      const auto& set = overlay->labels.label_sets[overlay->labels.cell_label[grid.Index({c, r})]];
      for (std::size_t k = 0; k < overlay->prop_index.size(); ++k) {
        if (std::binary_search(set.begin(), set.end(), overlay->prop_index[k])) {
          canvas.FillRect(c * px, y0, (c + 1) * px, y0 + px, PaletteColour(k + 3), 0.3);
        }
      }
    }
  }
  if (plan == nullptr) return canvas.Encode();
  auto cell_centre = [&](const map::Cell& c) -> std::array<double, 2> {
    return {(c.col + 0.5) * px, (h - c.row - 0.5) * px};
  };
  auto world = [&](const std::array<double, 2>& p) -> std::array<double, 2> {
    return {(p[0] - grid.origin_x()) / grid.resolution() * px,
            (h - (p[1] - grid.origin_y()) / grid.resolution()) * px};
  };
  const double stroke = std::max(1.0, px * 0.25);
  for (std::size_t i = 1; i < plan->cells.size(); ++i) {
    canvas.Line(cell_centre(plan->cells[i - 1]), cell_centre(plan->cells[i]), stroke,
                {0x1f, 0x1f, 0x1f});
  }
  for (std::size_t i = 1; i < plan->waypoints.size(); ++i) {
    canvas.Line(world(plan->waypoints[i - 1]), world(plan->waypoints[i]), stroke,
                {0xd6, 0x27, 0x28});
  }
  if (!plan->cells.empty() || !plan->waypoints.empty()) {
    const auto start =
        plan->waypoints.empty() ? cell_centre(plan->cells.front()) : world(plan->waypoints.front());
    const auto goal =
        plan->waypoints.empty() ? cell_centre(plan->cells.back()) : world(plan->waypoints.back());
    const double radius = std::max(2.0, px * 0.6);
    canvas.Disc(goal[0], goal[1], radius, {0xd6, 0x27, 0x28});
    canvas.Disc(start[0], start[1], radius, {0x2c, 0xa0, 0x2c});
  }
  return canvas.Encode();
}

}  // namespace ltlcg::render
