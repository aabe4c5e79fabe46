#include "gridding/block_median.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "common/parallel.hpp"

namespace auvmag::gridding {
namespace {

constexpr std::uint32_t kOutside = UINT32_MAX;

/// The cell of (x, y), or kOutside: the frame's east and south edges belong to its last cells.
std::uint32_t cellOf(const Grid& frame, double x, double y) {
  const double east_m = frame.west_m + frame.cols * frame.cell_m;
  const double south_m = frame.north_m - frame.rows * frame.cell_m;
  if (!(x >= frame.west_m && x <= east_m && y <= frame.north_m && y >= south_m)) return kOutside;
  // The quotient can round across a cell boundary at the frame's very edges only.
  const double col = std::clamp(std::floor((x - frame.west_m) / frame.cell_m), 0.0,
                                static_cast<double>(frame.cols - 1));
  const double row = std::clamp(std::floor((frame.north_m - y) / frame.cell_m), 0.0,
                                static_cast<double>(frame.rows - 1));
  return static_cast<std::uint32_t>(row) * static_cast<std::uint32_t>(frame.cols) +
         static_cast<std::uint32_t>(col);
}

/// GMT's median of a block: the middle value, or the mean of the two middle ones. Reorders v.
double median(std::vector<double>& v) {
  const std::size_t half = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half), v.end());
  const double upper = v[half];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(half));
  return 0.5 * (lower + upper);
}

}  // namespace

std::vector<Sample> blockMedian(const std::vector<double>& east_m,
                                const std::vector<double>& north_m,
                                const std::vector<double>& value, const Grid& frame) {
  const std::size_t n = std::min({east_m.size(), north_m.size(), value.size()});
  const std::size_t cells = static_cast<std::size_t>(frame.cols) * frame.rows;
  if (n >= kOutside || cells >= kOutside) {
    throw Error("block median of " + std::to_string(n) + " samples over " + std::to_string(cells) +
                " cells: more than 2^32 - 1, split the survey");
  }
  // 32-bit cells and counts: half the memory of size_t at tens of millions of samples.
  std::vector<std::uint32_t> cell(n, kOutside);
  std::vector<std::uint32_t> start(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(east_m[i]) || !std::isfinite(north_m[i]) || !std::isfinite(value[i])) {
      continue;
    }
    cell[i] = cellOf(frame, east_m[i], north_m[i]);
    if (cell[i] != kOutside) ++start[cell[i] + 1];
  }
  std::size_t filled = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    filled += start[c + 1] > 0;
    start[c + 1] += start[c];
  }
  std::vector<std::uint32_t> order(start[cells]);
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (cell[i] != kOutside) order[next[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
  }
  cell = {};
  // The cells' medians in pieces over the cores, joined in cell order.
  constexpr std::size_t kCellsPerPiece = 1 << 16;
  std::vector<std::vector<Sample>> pieces((cells + kCellsPerPiece - 1) / kCellsPerPiece);
  parallelPieces(cells, kCellsPerPiece, [&](std::size_t first, std::size_t end) {
    std::vector<Sample>& out = pieces[first / kCellsPerPiece];
    std::vector<double> x, y, z;
    for (std::size_t c = first; c < end; ++c) {
      if (start[c] == start[c + 1]) continue;
      x.clear();
      y.clear();
      z.clear();
      for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
        x.push_back(east_m[order[k]]);
        y.push_back(north_m[order[k]]);
        z.push_back(value[order[k]]);
      }
      out.push_back({median(x), median(y), median(z)});
    }
  });
  // Freed as soon as done with: the thinning is the grid step's peak of memory.
  order = {};
  start = {};
  std::vector<Sample> thinned;
  thinned.reserve(filled);
  for (std::vector<Sample>& piece : pieces) {
    thinned.insert(thinned.end(), piece.begin(), piece.end());
    piece = {};
  }
  return thinned;
}

}  // namespace auvmag::gridding
