#include "client/render/colours.h"

#include <cmath>
#include <iterator>

#include "absl/strings/str_format.h"

namespace ltlcg::render {

Rgb PaletteColour(std::size_t i) {
  static constexpr Rgb kPalette[] = {{0x4e, 0x79, 0xa7}, {0xf2, 0x8e, 0x2b}, {0xe1, 0x57, 0x59},
                                     {0x76, 0xb7, 0xb2}, {0x59, 0xa1, 0x4f}, {0xed, 0xc9, 0x48},
                                     {0xb0, 0x7a, 0xa1}, {0xff, 0x9d, 0xa7}, {0x9c, 0x75, 0x5f},
                                     {0xba, 0xb0, 0xac}};
  if (i < std::size(kPalette)) return kPalette[i];
  // HSL(hue, 60 %, 55 %) to RGB.
  const double hue = std::fmod(static_cast<double>(i) * 137.508, 360.0) / 60.0;
  const double s = 0.6, l = 0.55;
  const double chroma = (1 - std::fabs(2 * l - 1)) * s;
  const double x = chroma * (1 - std::fabs(std::fmod(hue, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0:
      r = chroma, g = x;
      break;
    case 1:
      r = x, g = chroma;
      break;
    case 2:
      g = chroma, b = x;
      break;
    case 3:
      g = x, b = chroma;
      break;
    case 4:
      r = x, b = chroma;
      break;
    default:
      r = chroma, b = x;
      break;
  }
  const double m = l - chroma / 2;
  auto byte = [&](double v) { return static_cast<std::uint8_t>(std::lround((v + m) * 255)); };
  return {byte(r), byte(g), byte(b)};
}

Rgb ClassColour(const map::SemanticClass& c, std::size_t ordinal) {
  switch (c.reserved) {
    case map::Reserved::kFree:
      return {0xff, 0xff, 0xff};
    case map::Reserved::kNull:
      return {0x40, 0x40, 0x40};
    case map::Reserved::kUnknown:
      return {0xa0, 0xa0, 0xa0};
    case map::Reserved::kNone:
      break;
  }
  if (c.name == "wall") return {0x20, 0x20, 0x20};
  return PaletteColour(ordinal);
}

std::string Hex(Rgb c) { return absl::StrFormat("#%02x%02x%02x", c.r, c.g, c.b); }

}  // namespace ltlcg::render
