// Felzenszwalb-Huttenlocher squared EDT, in exact integer arithmetic (see the header).
#include "core/map/distance_transform.h"

#include <algorithm>

namespace ltlcg::map {
namespace {

// One row of the second pass: out[x] = min_q f[q] + (x - q)^2 over the q with finite f.
// The lower envelope of the parabolas is built left to right; parabola intersections are
// compared by cross-multiplication, so no division and no rounding. Wide is the integer type of
// the products (int64 suffices while width and height stay below 2^20; __int128 beyond).
template <typename Wide>
void LowerEnvelope(std::int32_t n, const std::int64_t* f, std::int64_t* out,
                   std::vector<std::int32_t>& v) {
  auto F = [&](std::int32_t q) { return static_cast<Wide>(f[q]) + static_cast<Wide>(q) * q; };
  std::int32_t k = -1;  // index of the rightmost parabola in the envelope
  for (std::int32_t q = 0; q < n; ++q) {
    if (f[q] == kEdtInfinity) continue;
    // Pop v[k] while the new parabola q overtakes it no later than v[k] overtakes v[k-1]:
    // s(v[k], q) <= s(v[k-1], v[k]).
    while (k >= 1) {
      const std::int32_t a = v[k - 1], b = v[k];
      if ((F(q) - F(b)) * (b - a) <= (F(b) - F(a)) * (q - b)) {
        --k;
      } else {
        break;
      }
    }
    v[++k] = q;
  }
  if (k < 0) {
    std::fill(out, out + n, kEdtInfinity);
    return;
  }
  const std::int32_t last = k;
  k = 0;
  for (std::int32_t x = 0; x < n; ++x) {
    // Advance while the next parabola is already lower at x: s(v[k], v[k+1]) < x.
    while (k < last && F(v[k + 1]) - F(v[k]) < static_cast<Wide>(2) * x * (v[k + 1] - v[k])) {
      ++k;
    }
    const std::int64_t dx = x - v[k];
    out[x] = dx * dx + f[v[k]];
  }
}

}  // namespace

void SquaredDistanceTransform(std::int32_t width, std::int32_t height,
                              std::span<const std::uint8_t> seeds, std::span<std::int64_t> out) {
  const std::int64_t n = static_cast<std::int64_t>(width) * height;
  // Pass 1, down the columns (row by row, so memory is walked in order): vertical distance to
  // the nearest seed in the same column, then squared.
  std::int64_t* o = out.data();
  for (std::int32_t x = 0; x < width; ++x) o[x] = seeds[x] ? 0 : kEdtInfinity;
  for (std::int32_t y = 1; y < height; ++y) {
    const std::int64_t row = static_cast<std::int64_t>(y) * width;
    for (std::int32_t x = 0; x < width; ++x) {
      const std::int64_t up = o[row - width + x];
      o[row + x] = seeds[row + x] ? 0 : (up == kEdtInfinity ? kEdtInfinity : up + 1);
    }
  }
  for (std::int32_t y = height - 2; y >= 0; --y) {
    const std::int64_t row = static_cast<std::int64_t>(y) * width;
    for (std::int32_t x = 0; x < width; ++x) {
      const std::int64_t down = o[row + width + x];
      if (down != kEdtInfinity && down + 1 < o[row + x]) o[row + x] = down + 1;
    }
  }
  for (std::int64_t i = 0; i < n; ++i) {
    if (o[i] != kEdtInfinity) o[i] *= o[i];
  }
  // Pass 2, along the rows: exact 1D squared EDT of the column results.
  std::vector<std::int64_t> f(static_cast<std::size_t>(width));
  std::vector<std::int32_t> v(static_cast<std::size_t>(width));
  const bool narrow = width < (1 << 20) && height < (1 << 20);
  for (std::int32_t y = 0; y < height; ++y) {
    std::int64_t* row = o + static_cast<std::int64_t>(y) * width;
    std::copy(row, row + width, f.begin());
    if (narrow) {
      LowerEnvelope<std::int64_t>(width, f.data(), row, v);
    } else {
      LowerEnvelope<__int128>(width, f.data(), row, v);
    }
  }
}

std::vector<std::int64_t> SquaredDistanceTransform(std::int32_t width, std::int32_t height,
                                                   std::span<const std::uint8_t> seeds) {
  std::vector<std::int64_t> out(static_cast<std::size_t>(width) * height);
  SquaredDistanceTransform(width, height, seeds, out);
  return out;
}

}  // namespace ltlcg::map
