// Netpbm image reader for the ROS map_server importer: PGM (P2 ASCII, P5 binary) and PPM
// (P3 ASCII, P6 binary), 8-bit (maxval <= 255) or 16-bit big-endian (maxval <= 65535).
// Headers and sizes are validated before any allocation; truncated or malformed data is an
// error, never a partial image.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace ltlcg::map {

struct PnmImage {
  std::int32_t width = 0, height = 0;
  std::int32_t channels = 1;  // 1 (PGM) or 3 (PPM)
  std::int32_t maxval = 255;
  // Row 0 is the TOP row of the picture (file order); samples row-major, channel-interleaved.
  std::vector<std::uint16_t> samples;
  std::uint16_t at(std::int32_t col, std::int32_t row, std::int32_t channel = 0) const {
    return samples[(static_cast<std::size_t>(row) * width + col) * channels + channel];
  }
};

// O(bytes). max_pixels bounds width x height (checked with overflow-safe arithmetic).
absl::StatusOr<PnmImage> ParsePnm(std::string_view bytes, std::int64_t max_pixels);

}  // namespace ltlcg::map
