// Helpers shared by the core/map tests: tiny grids built from ASCII art.
#pragma once

#include <string>
#include <vector>

#include "core/map/semantic_grid.h"
#include "gtest/gtest.h"

namespace ltlcg::map::testing {

// Rows are given top row first (as drawn) and stored so that the first string is the highest
// row index, matching the picture. '.' free (id 0), '#' wall (id 1), letters a..e ids 2..6.
inline std::vector<SemanticClass> ArtClasses(double radius) {
  std::vector<SemanticClass> cls = {{0, "free", true, 0, Reserved::kNone},
                                    {1, "wall", false, 0, Reserved::kNone}};
  for (int i = 0; i < 5; ++i) {
    cls.push_back(
        {2 + i, std::string(1, static_cast<char>('a' + i)), false, radius, Reserved::kNone});
  }
  return cls;
}

inline std::int32_t ArtId(char ch) {
  if (ch == '.') return 0;
  if (ch == '#') return 1;
  return 2 + (ch - 'a');
}

inline SemanticGrid GridFromArt(const std::vector<std::string>& art, double resolution = 1.0,
                                double radius = 1.0, std::vector<ObjectInstance> objects = {}) {
  const auto h = static_cast<std::int32_t>(art.size());
  const auto w = static_cast<std::int32_t>(art[0].size());
  std::vector<std::int32_t> cells(static_cast<std::size_t>(w) * h);
  for (std::int32_t r = 0; r < h; ++r) {
    for (std::int32_t c = 0; c < w; ++c) {
      cells[static_cast<std::size_t>(r) * w + c] = ArtId(art[h - 1 - r][c]);
    }
  }
  auto g = SemanticGrid::Create(w, h, resolution, 0, 0, ArtClasses(radius), std::move(cells),
                                std::move(objects));
  EXPECT_TRUE(g.ok()) << g.status();
  return *std::move(g);
}

}  // namespace ltlcg::map::testing
