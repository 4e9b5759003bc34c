// OctoMap .bt/.ot import with up-front validation; see octomap_import.h.
#include "core/map/octomap_import.h"

#include <cmath>
#include <cstring>
#include <istream>
#include <streambuf>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "core/map/load.h"
#include "core/util/status_macros.h"
#include "octomap/ColorOcTree.h"
#include "octomap/OcTree.h"

namespace ltlcg::map {
namespace {

constexpr absl::string_view kBinaryMagic = "# Octomap OcTree binary file";
constexpr absl::string_view kFullMagic = "# Octomap OcTree file";
constexpr int kTreeDepth = 16;  // octomap::OcTree's fixed depth: leaves at depth 16

absl::Status OctreeError(const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("octomap: ", what));
}

struct Header {
  OctreeFormat format = OctreeFormat::kBinary;
  std::string id;
  std::int64_t size = -1;
  double res = 0;
  std::size_t data_offset = 0;
};

absl::StatusOr<Header> ParseHeader(std::string_view raw) {
  // Abseil here is built with its own string_view type; its string helpers need it.
  const absl::string_view bytes(raw.data(), raw.size());
  Header h;
  std::size_t pos = 0;
  auto next_line = [&]() -> std::optional<absl::string_view> {
    if (pos >= bytes.size()) return std::nullopt;
    const std::size_t end = bytes.find('\n', pos);
    if (end == absl::string_view::npos) {
      // No newline: the header never reached "data".
      pos = bytes.size();
      return std::nullopt;
    }
    absl::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  };
  auto first = next_line();
  if (!first) return OctreeError("not an OctoMap file (no header line)");
  if (absl::StartsWith(*first, kBinaryMagic)) {
    h.format = OctreeFormat::kBinary;
  } else if (absl::StartsWith(*first, kFullMagic)) {
    h.format = OctreeFormat::kFull;
  } else {
    return OctreeError(absl::StrCat("not an OctoMap file: the first line must be '", kBinaryMagic,
                                    "' or '", kFullMagic, "'"));
  }
  for (int lines = 0;; ++lines) {
    if (lines > 1000) return OctreeError("header has more than 1000 lines");
    auto line = next_line();
    if (!line) return OctreeError("truncated header: no 'data' line");
    const absl::string_view text = absl::StripAsciiWhitespace(*line);
    if (text.empty() || text[0] == '#') continue;
    std::vector<absl::string_view> tok =
        absl::StrSplit(text, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    if (tok[0] == "data") {
      h.data_offset = pos;
      break;
    }
    if (tok.size() != 2) {
      return OctreeError(absl::StrCat("bad header line '", std::string(text.substr(0, 80)), "'"));
    }
    if (tok[0] == "id") {
      h.id = std::string(tok[1]);
    } else if (tok[0] == "size") {
      if (!absl::SimpleAtoi(tok[1], &h.size) || h.size < 0) {
        return OctreeError(absl::StrCat("bad size '", std::string(tok[1]), "'"));
      }
    } else if (tok[0] == "res") {
      if (!absl::SimpleAtod(tok[1], &h.res) || !std::isfinite(h.res) || h.res < 1e-6 ||
          h.res > 1e6) {
        return OctreeError(absl::StrCat("bad resolution '", std::string(tok[1]),
                                        "' (need a number in [1e-6, 1e6] metres)"));
      }
    }
    // Other keywords are skipped, as OctoMap does.
  }
  if (h.res == 0) return OctreeError("header has no 'res' line");
  if (h.size < 0) return OctreeError("header has no 'size' line");
  if (h.format == OctreeFormat::kBinary) {
    // .bt stores occupancy only, whatever tree type wrote it.
    if (!h.id.empty() && h.id != "OcTree" && h.id != "ColorOcTree") {
      return OctreeError(absl::StrCat("unsupported tree type '", h.id, "' in a .bt file"));
    }
  } else if (h.id != "OcTree" && h.id != "ColorOcTree") {
    return OctreeError(
        absl::StrCat("unsupported tree type '", h.id, "' (supported: OcTree, ColorOcTree)"));
  }
  return h;
}

// Walks the .bt node stream (2 bytes per inner node: a 2-bit code per child, 00 unknown,
// 10 free leaf, 01 occupied leaf, 11 inner) depth first, exactly in OctoMap's read order.
absl::StatusOr<std::int64_t> ValidateBinaryStream(std::string_view data, std::int64_t max_nodes) {
  struct Frame {
    int depth;
    int pending;  // inner children still to read
  };
  Frame stack[kTreeDepth + 1];
  int top = -1;
  std::size_t pos = 0;
  std::int64_t nodes = 0;
  auto read_node = [&](int depth) -> absl::Status {
    if (data.size() - pos < 2) return OctreeError("truncated node data");
    const auto b0 = static_cast<unsigned char>(data[pos]);
    const auto b1 = static_cast<unsigned char>(data[pos + 1]);
    pos += 2;
    int inner = 0, leaves = 0;
    for (int i = 0; i < 8; ++i) {
      const unsigned b = i < 4 ? b0 : b1;
      const unsigned code = (b >> (2 * (i % 4))) & 3u;
      if (code == 3)
        ++inner;
      else if (code != 0)
        ++leaves;
    }
    if (inner > 0 && depth + 1 >= kTreeDepth) {
      return OctreeError(absl::StrCat("node data nests deeper than ", kTreeDepth, " levels"));
    }
    if (depth > 0 && inner == 0 && leaves == 0) {
      return OctreeError("inner node without children");
    }
    nodes += 1 + leaves;
    if (nodes > max_nodes) {
      return absl::ResourceExhaustedError(absl::StrCat("octomap: more than ", max_nodes, " nodes"));
    }
    stack[++top] = {depth, inner};
    return absl::OkStatus();
  };
  LTLCG_RETURN_IF_ERROR(read_node(0));
  while (top >= 0) {
    Frame& f = stack[top];
    if (f.pending == 0) {
      --top;
      continue;
    }
    --f.pending;
    LTLCG_RETURN_IF_ERROR(read_node(f.depth + 1));
  }
  return nodes;
}

// Walks the .ot node stream (per node: its value, then a byte of child flags; children follow
// depth first in child order). value_bytes: 4 (float log-odds) or 7 (+ RGB for ColorOcTree).
absl::StatusOr<std::int64_t> ValidateFullStream(std::string_view data, std::size_t value_bytes,
                                                std::int64_t max_nodes) {
  struct Frame {
    int depth;
    unsigned pending;  // child flag bits still to read
  };
  Frame stack[kTreeDepth + 2];
  int top = -1;
  std::size_t pos = 0;
  std::int64_t nodes = 0;
  auto read_node = [&](int depth) -> absl::Status {
    if (data.size() - pos < value_bytes + 1) return OctreeError("truncated node data");
    float value;
    std::memcpy(&value, data.data() + pos, sizeof(value));
    if (!std::isfinite(value)) return OctreeError("node with a non-finite occupancy value");
    const auto children = static_cast<unsigned char>(data[pos + value_bytes]);
    pos += value_bytes + 1;
    if (children != 0 && depth >= kTreeDepth) {
      return OctreeError(absl::StrCat("node data nests deeper than ", kTreeDepth, " levels"));
    }
    if (++nodes > max_nodes) {
      return absl::ResourceExhaustedError(absl::StrCat("octomap: more than ", max_nodes, " nodes"));
    }
    stack[++top] = {depth, children};
    return absl::OkStatus();
  };
  LTLCG_RETURN_IF_ERROR(read_node(0));
  while (top >= 0) {
    Frame& f = stack[top];
    if (f.pending == 0) {
      --top;
      continue;
    }
    f.pending &= f.pending - 1;  // children are read in increasing child index
    LTLCG_RETURN_IF_ERROR(read_node(f.depth + 1));
  }
  return nodes;
}

// An istream over memory the caller keeps alive, so OctoMap reads without a copy.
class ViewBuf : public std::streambuf {
 public:
  explicit ViewBuf(std::string_view v) {
    char* p = const_cast<char*>(v.data());  // read-only use: only get-area pointers
    setg(p, p, p + v.size());
  }
};

template <typename Tree>
void VisitLeaves(const Tree& tree, const std::vector<PaletteEntry>& palette, double tolerance,
                 const ImportClasses& classes, const std::function<void(const Voxel&)>& visit) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    Voxel v;
    v.x = it.getX();
    v.y = it.getY();
    v.z = it.getZ();
    v.size = it.getSize();
    v.occupied = tree.isNodeOccupied(*it);
    if constexpr (std::is_same_v<Tree, octomap::ColorOcTree>) {
      if (v.occupied) {
        const octomap::ColorOcTreeNode::Color c = it->getColor();
        const auto id = MatchColor(palette, Rgb{c.r, c.g, c.b}, tolerance);
        if (id && classes.IsSemantic(*id)) {
          v.labelled = true;
          v.class_id = *id;
        }
      }
    }
    visit(v);
  }
}

}  // namespace

absl::StatusOr<std::unique_ptr<octomap::AbstractOccupancyOcTree>> ReadOctree(
    std::string_view bytes, std::int64_t max_nodes) {
  LTLCG_ASSIGN_OR_RETURN(Header h, ParseHeader(bytes));
  const std::string_view data = bytes.substr(h.data_offset);
  if (h.size == 0) return OctreeError("the octree is empty (size 0)");
  std::int64_t nodes = 0;
  if (h.format == OctreeFormat::kBinary) {
    LTLCG_ASSIGN_OR_RETURN(nodes, ValidateBinaryStream(data, max_nodes));
  } else {
    const std::size_t value_bytes = h.id == "ColorOcTree" ? 7 : 4;
    LTLCG_ASSIGN_OR_RETURN(nodes, ValidateFullStream(data, value_bytes, max_nodes));
  }
  if (nodes != h.size) {
    return OctreeError(
        absl::StrCat("the header announces ", h.size, " nodes, the data holds ", nodes));
  }
  try {
    ViewBuf buf(data);
    std::istream in(&buf);
    std::unique_ptr<octomap::AbstractOccupancyOcTree> tree;
    if (h.format == OctreeFormat::kBinary) {
      auto t = std::make_unique<octomap::OcTree>(h.res);
      t->readBinaryData(in);
      tree = std::move(t);
    } else if (h.id == "ColorOcTree") {
      auto t = std::make_unique<octomap::ColorOcTree>(h.res);
      t->readData(in);
      tree = std::move(t);
    } else {
      auto t = std::make_unique<octomap::OcTree>(h.res);
      t->readData(in);
      tree = std::move(t);
    }
    if (!in) return OctreeError("reading the node data failed");
    if (static_cast<std::int64_t>(tree->size()) != nodes) {
      return OctreeError(absl::StrCat("read ", tree->size(), " nodes, expected ", nodes));
    }
    return tree;
  } catch (const std::exception& e) {
    return OctreeError(absl::StrCat("reading the tree failed: ", e.what()));
  }
}

VoxelSource OctreeVoxels(const octomap::AbstractOccupancyOcTree& tree,
                         const OctomapImportOptions& options) {
  VoxelSource src;
  src.resolution = tree.getResolution();
  double min_z = 0, max_z = 0;
  tree.getMetricMin(src.min_x, src.min_y, min_z);
  tree.getMetricMax(src.max_x, src.max_y, max_z);
  const double out_res = options.projection.resolution.value_or(src.resolution);
  src.classes = options.classes.Resolve(out_res);
  const auto* color = dynamic_cast<const octomap::ColorOcTree*>(&tree);
  const auto* plain = dynamic_cast<const octomap::OcTree*>(&tree);
  src.for_each_voxel =
      [color, plain, palette = options.classes.Palette(),
       tolerance = options.classes.color_tolerance,
       classes = MakeImportClasses(src.classes)](const std::function<void(const Voxel&)>& visit) {
        if (color) VisitLeaves(*color, palette, tolerance, classes, visit);
        if (plain) VisitLeaves(*plain, palette, tolerance, classes, visit);
      };
  return src;
}

absl::StatusOr<SemanticGrid> ImportOctomap(std::string_view bytes,
                                           const OctomapImportOptions& options) {
  LTLCG_RETURN_IF_ERROR(ValidateProjectionOptions(options.projection));
  LTLCG_ASSIGN_OR_RETURN(auto tree, ReadOctree(bytes, options.max_nodes));
  try {
    return ProjectToGrid(OctreeVoxels(*tree, options), options.projection, options.limits);
  } catch (const std::exception& e) {
    return OctreeError(absl::StrCat("projection failed: ", e.what()));
  }
}

absl::StatusOr<SemanticGrid> LoadOctomapFile(const std::string& path,
                                             const OctomapImportOptions& options) {
  LTLCG_ASSIGN_OR_RETURN(std::string bytes, ReadFileBytes(path));
  return ImportOctomap(bytes, options);
}

}  // namespace ltlcg::map
