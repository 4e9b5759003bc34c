#include "core/plan/safe_components.h"

#include <algorithm>

namespace ltlcg::plan {
namespace {

// Union-find over provisional component ids, with path halving.
std::int32_t Find(std::vector<std::int32_t>& parent, std::int32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

std::vector<std::uint8_t> SafeComponents::LabelsReachableFrom(PaddedIndex p,
                                                              std::size_t num_labels) const {
  std::vector<std::uint8_t> reachable(num_labels, 0);
  if (p >= component.size() || component[p] < 0) return reachable;
  for (std::uint32_t l : LabelsOf(component[p])) {
    if (l < num_labels) reachable[l] = 1;
  }
  return reachable;
}

SafeComponents ComputeSafeComponents(const GridGraph& graph,
                                     std::span<const std::uint32_t> cell_label) {
  // Two row-major passes (classic connected-component labelling): the first gives each safe
  // cell its west or north neighbour's provisional id and records where the two meet, the
  // second resolves ids to dense components and collects each component's labels. Sequential
  // memory access throughout, which on a 2000 x 2000 map is several times faster than a flood.
  SafeComponents out;
  out.component.assign(graph.padded_size(), -1);
  std::int32_t* comp = out.component.data();
  const std::uint8_t* safe = graph.padded_safe().data();
  const std::int32_t w = graph.stride();
  std::vector<std::int32_t> parent;
  for (std::int32_t r = 0; r < graph.height(); ++r) {
    const PaddedIndex row = graph.Pad({0, r});
    for (PaddedIndex p = row; p < row + static_cast<PaddedIndex>(graph.width()); ++p) {
      if (!safe[p]) continue;
      const std::int32_t west = comp[p - 1], north = comp[p - w];
      if (west >= 0) {
        comp[p] = west;
        if (north >= 0 && north != west) {
          const std::int32_t a = Find(parent, west), b = Find(parent, north);
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
      } else if (north >= 0) {
        comp[p] = north;
      } else {
        comp[p] = static_cast<std::int32_t>(parent.size());
        parent.push_back(comp[p]);
      }
    }
  }
  // Dense ids in order of first appearance.
  std::vector<std::int32_t> dense(parent.size(), -1);
  std::int32_t num_components = 0;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    const std::int32_t root = Find(parent, static_cast<std::int32_t>(i));
    if (dense[root] < 0) dense[root] = num_components++;
    dense[i] = dense[root];
  }
  // (component, label) pairs; runs of equal pairs, the common case, are recorded once. The
  // components' sizes are counted per run of safe cells along a row (one component each), in
  // 4 bytes per component (fewer than 2^32 cells): a hostile checkerboard has one component
  // per two cells.
  std::vector<std::uint64_t> pairs;
  std::vector<std::uint32_t> cells(static_cast<std::size_t>(num_components), 0);
  std::uint64_t previous = ~std::uint64_t{0};
  for (std::int32_t r = 0; r < graph.height(); ++r) {
    const PaddedIndex row = graph.Pad({0, r});
    const std::uint32_t* labels = cell_label.data() + static_cast<std::size_t>(r) * graph.width();
    std::int32_t run_begin = 0;
    for (std::int32_t c = 0; c < graph.width(); ++c) {
      std::int32_t& id = comp[row + c];
      if (id < 0) {
        if (c > run_begin) cells[comp[row + c - 1]] += c - run_begin;
        run_begin = c + 1;
        continue;
      }
      id = dense[id];
      const std::uint64_t pair = (static_cast<std::uint64_t>(id) << 32) | labels[c];
      if (pair != previous) pairs.push_back(pair);
      previous = pair;
    }
    if (graph.width() > run_begin)
      cells[comp[row + graph.width() - 1]] += graph.width() - run_begin;
  }
  for (std::uint32_t n : cells) {
    out.largest_component_cells = std::max<std::int64_t>(out.largest_component_cells, n);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  // Sorted by component, then label: one pass fills the flat table.
  out.label_begin.assign(static_cast<std::size_t>(num_components) + 1, 0);
  out.label_ids.reserve(pairs.size());
  for (std::uint64_t pair : pairs) {
    ++out.label_begin[(pair >> 32) + 1];
    out.label_ids.push_back(static_cast<std::uint32_t>(pair & 0xffffffffu));
  }
  for (std::int32_t c = 0; c < num_components; ++c) out.label_begin[c + 1] += out.label_begin[c];
  return out;
}

}  // namespace ltlcg::plan
