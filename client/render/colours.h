// Colours shared by the map renderers (SVG and PNG), so a class or a proposition has the same
// colour in every picture of the same map: a fixed qualitative palette (Tableau 10) first, then
// hues spread by the golden angle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/map/semantic_grid.h"

namespace ltlcg::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

Rgb PaletteColour(std::size_t i);
// Reserved classes in greys (free white, null dark, unknown light), others from the palette.
Rgb ClassColour(const map::SemanticClass& c, std::size_t ordinal);
std::string Hex(Rgb c);  // "#rrggbb"

}  // namespace ltlcg::render
