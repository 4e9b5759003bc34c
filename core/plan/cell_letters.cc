#include "core/plan/cell_letters.h"

namespace ltlcg::plan {

CellLetters IndexCellLetters(const GridGraph& graph, std::span<const std::uint32_t> cell_label,
                             std::size_t num_letters) {
  CellLetters out;
  out.of_cell.assign(graph.padded_size(), 0);
  out.begin.assign(num_letters + 1, 0);
  // One pass over the map copies the letters and collects the safe cells to list (few:
  // objects and their surroundings); a counting sort of those orders them by letter.
  std::vector<PaddedIndex> listed;
  for (std::int32_t r = 0; r < graph.height(); ++r) {
    const std::uint32_t* src = cell_label.data() + static_cast<std::size_t>(r) * graph.width();
    const PaddedIndex first = graph.Pad({0, r});
    std::int32_t* dst = out.of_cell.data() + first;
    for (std::int32_t c = 0; c < graph.width(); ++c) {
      dst[c] = static_cast<std::int32_t>(src[c]);
      if (src[c] != 0 && graph.Safe(first + c)) {
        ++out.begin[src[c] + 1];
        listed.push_back(first + c);
      }
    }
  }
  for (std::size_t a = 0; a < num_letters; ++a) out.begin[a + 1] += out.begin[a];
  out.cells.resize(listed.size());
  std::vector<std::uint32_t> next(out.begin.begin(), out.begin.end() - 1);
  for (PaddedIndex p : listed) out.cells[next[out.of_cell[p]]++] = p;
  return out;
}

}  // namespace ltlcg::plan
