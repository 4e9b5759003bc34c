#include "core/plan/safe_components.h"

#include <algorithm>
#include <cstring>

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

// The first cell in [p, end) whose safe byte (0 or 1) is not `value`, or end; eight bytes at a
// time while they all equal it (maps are mostly long runs of free space or of walls).
PaddedIndex SkipRun(const std::uint8_t* safe, PaddedIndex p, PaddedIndex end, std::uint8_t value) {
  const std::uint64_t all = value * std::uint64_t{0x0101010101010101};
  for (std::uint64_t word; p + 8 <= end; p += 8) {
    std::memcpy(&word, safe + p, 8);
    if (word != all) break;
  }
  while (p < end && safe[p] == value) ++p;
  return p;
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
  // Run-based connected-component labelling (two passes over the rows): the first splits each
  // row into runs of safe cells, gives each run a provisional id and unites it with the runs
  // of the row above that share a column (4-connected); the second resolves the ids to dense
  // components, fills each run's cells with its component and collects the component's
  // labels. Per cell only a byte test and, in the second pass, a fill and a label compare:
  // the unions are per run, and sequential access throughout is several times faster than a
  // flood on a 2000 x 2000 map.
  struct Run {
    PaddedIndex begin, end;  // padded cells [begin, end) of one row
    std::int32_t id;         // provisional
  };
  SafeComponents out;
  const std::uint8_t* safe = graph.padded_safe().data();
  const PaddedIndex w = static_cast<PaddedIndex>(graph.stride());
  std::vector<std::int32_t> parent;
  std::vector<Run> runs;
  std::size_t above_begin = 0, above_end = 0;  // the previous row's runs in `runs`
  for (std::int32_t r = 0; r < graph.height(); ++r) {
    const PaddedIndex row = graph.Pad({0, r});
    const PaddedIndex row_end = row + static_cast<PaddedIndex>(graph.width());
    const std::size_t row_first = runs.size();
    std::size_t above = above_begin;
    for (PaddedIndex p = SkipRun(safe, row, row_end, 0); p < row_end;
         p = SkipRun(safe, p, row_end, 0)) {
      const PaddedIndex begin = p;
      p = SkipRun(safe, p, row_end, 1);
      const auto id = static_cast<std::int32_t>(parent.size());
      parent.push_back(id);
      // Runs above sharing a column: [a.begin + w, a.end + w) meets [begin, p).
      while (above < above_end && runs[above].end + w <= begin) ++above;
      for (std::size_t a = above; a < above_end && runs[a].begin + w < p; ++a) {
        const std::int32_t x = Find(parent, id), y = Find(parent, runs[a].id);
        if (x != y) parent[std::max(x, y)] = std::min(x, y);
      }
      runs.push_back({begin, p, id});
    }
    above_begin = row_first;
    above_end = runs.size();
  }
  // Dense ids in order of first appearance.
  std::vector<std::int32_t> dense(parent.size(), -1);
  std::int32_t num_components = 0;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    const std::int32_t root = Find(parent, static_cast<std::int32_t>(i));
    if (dense[root] < 0) dense[root] = num_components++;
    dense[i] = dense[root];
  }
  // (component, label) pairs; runs of equal pairs, the common case, are recorded once. Sizes
  // in 4 bytes per component (fewer than 2^32 cells): a hostile checkerboard has one component
  // per two cells.
  out.component.assign(graph.padded_size(), -1);
  std::int32_t* comp = out.component.data();
  std::vector<std::uint64_t> pairs;
  std::vector<std::uint32_t> cells(static_cast<std::size_t>(num_components), 0);
  std::uint64_t previous = ~std::uint64_t{0};
  for (const Run& run : runs) {
    const std::int32_t id = dense[run.id];
    std::fill(comp + run.begin, comp + run.end, id);
    cells[id] += run.end - run.begin;
    const map::Cell first = graph.Unpad(run.begin);
    const std::uint32_t* labels =
        cell_label.data() + static_cast<std::size_t>(first.row) * graph.width() + first.col;
    const std::uint64_t high = static_cast<std::uint64_t>(id) << 32;
    const PaddedIndex length = run.end - run.begin;
    if ((high | labels[0]) != previous) pairs.push_back(high | labels[0]);
    for (PaddedIndex k = 1; k < length; ++k) {
      if (labels[k] != labels[k - 1]) pairs.push_back(high | labels[k]);
    }
    previous = high | labels[length - 1];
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
