#include "mapfkc/format/disk_fit.hpp"

#include <algorithm>
#include <cmath>

#include "mapfkc/format/direction.hpp"

namespace mapfkc {
namespace {

// The open disk swept along the segment overlaps no blocked cell and stays
// in the map.
bool clear(const Grid& grid, double radius, Cell a, Cell b) {
  const int k = static_cast<int>(std::ceil(radius + 0.5));
  for (int by = std::min(a.y, b.y) - k; by <= std::max(a.y, b.y) + k; ++by) {
    for (int bx = std::min(a.x, b.x) - k; bx <= std::max(a.x, b.x) + k; ++bx) {
      if (grid.passable(bx, by)) continue;
      if (segment_to_square(a, b, bx, by) < radius) return false;
    }
  }
  return true;
}

}  // namespace

double segment_to_square(Cell a, Cell b, int bx, int by) {
  const double dx =
      std::max({0.0, (bx - 0.5) - std::max(a.x, b.x), std::min(a.x, b.x) - (bx + 0.5)});
  const double dy =
      std::max({0.0, (by - 0.5) - std::max(a.y, b.y), std::min(a.y, b.y) - (by + 0.5)});
  return std::hypot(dx, dy);
}

DiskFit::DiskFit(const Grid& grid, double radius_m)
    : bits_(static_cast<std::size_t>(grid.cell_count()), 0) {
  // Up to half a cell, a disk on a passable cell's centre, or between two
  // passable neighbours', is at least 0.5 from every other cell's square
  // (exactly, in binary): clear without a test.
  const bool small = radius_m <= 0.5;
  for (int i = 0; i < grid.cell_count(); ++i) {
    const Cell c = grid.cell(i);
    if (!grid.passable(c) || !(small || clear(grid, radius_m, c, c))) continue;
    std::uint8_t b = 1U;
    any_ = true;
    // A move that is clear is clear at its ends, so only cells the disk
    // rests on can move.
    for (int d = 0; d < static_cast<int>(kGridDirections.size()); ++d) {
      const Cell n = next_cell(c, kGridDirections[static_cast<std::size_t>(d)]);
      if (grid.passable(n) && (small || clear(grid, radius_m, c, n)))
        b = static_cast<std::uint8_t>(b | (2U << d));
    }
    bits_[static_cast<std::size_t>(i)] = b;
  }
}

}  // namespace mapfkc
