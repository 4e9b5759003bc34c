// Netpbm (PGM/PPM) reader; see pnm.h.
#include "core/map/pnm.h"

#include <cctype>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace ltlcg::map {
namespace {

class Reader {
 public:
  explicit Reader(std::string_view s) : s_(s) {}

  // Skips whitespace and '#' comments (which run to the end of the line).
  void SkipSpace() {
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n' && s_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        break;
      }
    }
  }

  // A decimal integer in [0, max]; error text names `what`.
  absl::StatusOr<std::int64_t> Int(const char* what, std::int64_t max) {
    SkipSpace();
    if (pos_ >= s_.size()) {
      return absl::InvalidArgumentError(absl::StrCat("image: truncated, expected ", what));
    }
    if (!std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
      return absl::InvalidArgumentError(absl::StrCat("image: expected ", what, " at byte ", pos_,
                                                     ", found '", std::string(1, s_[pos_]), "'"));
    }
    std::int64_t v = 0;
    while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
      v = v * 10 + (s_[pos_] - '0');
      if (v > max) {
        return absl::InvalidArgumentError(absl::StrCat("image: ", what, " is larger than ", max));
      }
      ++pos_;
    }
    return v;
  }

  std::size_t pos() const { return pos_; }
  void set_pos(std::size_t p) { pos_ = p; }
  std::string_view data() const { return s_; }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

}  // namespace

absl::StatusOr<PnmImage> ParsePnm(std::string_view bytes, std::int64_t max_pixels) {
  if (bytes.size() < 2 || bytes[0] != 'P' ||
      (bytes[1] != '2' && bytes[1] != '3' && bytes[1] != '5' && bytes[1] != '6')) {
    return absl::InvalidArgumentError(
        "image: not a PGM/PPM file (expected magic P2, P3, P5 or P6; PNG and other formats are "
        "not supported)");
  }
  const bool ascii = bytes[1] == '2' || bytes[1] == '3';
  PnmImage img;
  img.channels = (bytes[1] == '3' || bytes[1] == '6') ? 3 : 1;
  Reader in(bytes);
  in.set_pos(2);
  if (in.pos() < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[2])) &&
      bytes[2] != '#') {
    return absl::InvalidArgumentError("image: bad header, expected whitespace after the magic");
  }
  auto w = in.Int("width", 1 << 30);
  if (!w.ok()) return w.status();
  auto h = in.Int("height", 1 << 30);
  if (!h.ok()) return h.status();
  auto maxval = in.Int("maxval", 65535);
  if (!maxval.ok()) return maxval.status();
  if (*w == 0 || *h == 0) return absl::InvalidArgumentError("image: width and height must be > 0");
  if (*maxval == 0) return absl::InvalidArgumentError("image: maxval must be in 1..65535");
  if (*w * *h > max_pixels) {
    return absl::ResourceExhaustedError(
        absl::StrCat("image: ", *w, " x ", *h, " pixels, over the limit of ", max_pixels));
  }
  img.width = static_cast<std::int32_t>(*w);
  img.height = static_cast<std::int32_t>(*h);
  img.maxval = static_cast<std::int32_t>(*maxval);
  const std::size_t count = static_cast<std::size_t>(*w * *h) * img.channels;
  if (ascii) {
    // Each ASCII sample takes at least two bytes (digit + separator), except the last one.
    if ((bytes.size() - in.pos()) / 2 + 1 < count) {
      return absl::InvalidArgumentError(
          absl::StrCat("image: truncated, the header announces ", count, " samples"));
    }
    img.samples.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      auto v = in.Int("a pixel value", img.maxval);
      if (!v.ok()) return v.status();
      img.samples[i] = static_cast<std::uint16_t>(*v);
    }
    return img;
  }
  // Binary: exactly one whitespace byte after maxval, then the raster.
  if (in.pos() >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[in.pos()]))) {
    return absl::InvalidArgumentError("image: bad header, expected whitespace after maxval");
  }
  std::size_t p = in.pos() + 1;
  const std::size_t bps = img.maxval > 255 ? 2 : 1;
  if (bytes.size() - p < count * bps) {
    return absl::InvalidArgumentError(absl::StrCat(
        "image: truncated, ", bytes.size() - p, " raster bytes for ", count * bps, " announced"));
  }
  img.samples.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t v = static_cast<unsigned char>(bytes[p]);
    if (bps == 2) v = (v << 8) | static_cast<unsigned char>(bytes[p + 1]);
    p += bps;
    if (static_cast<std::int32_t>(v) > img.maxval) {
      return absl::InvalidArgumentError(
          absl::StrCat("image: pixel value ", v, " exceeds maxval ", img.maxval));
    }
    img.samples[i] = static_cast<std::uint16_t>(v);
  }
  return img;
}

}  // namespace ltlcg::map
