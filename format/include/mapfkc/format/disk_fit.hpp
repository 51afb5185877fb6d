// Where a disk of radius r fits the static map (formats.md, "World
// conventions"): resting on a cell centre, or sweeping the straight move to
// a neighbour's, the open disk overlaps no blocked cell and stays inside the
// map (cells outside it count as blocked). The generator places agents with
// it and the planner searches in it; neither may use the other, so the
// geometry lives here. Internal: not installed (format/CMakeLists.txt).
#pragma once

#include <cstdint>
#include <vector>

#include "mapfkc/format/grid.hpp"

namespace mapfkc {

/// Distance from the axis-aligned segment between the centres of `a` and `b`
/// (a point, or a one-cell move) to the closed square of cell (bx, by).
double segment_to_square(Cell a, Cell b, int bx, int by);

/// The disk at rest on each cell, and moving to each neighbour (direction d
/// as kGridDirections numbers it: E, S, W, N).
class DiskFit {
 public:
  DiskFit(const Grid& grid, double radius_m);

  /// A disk resting at the centre of this cell overlaps no blocked cell.
  bool rests(int cell) const { return (bits_[static_cast<std::size_t>(cell)] & 1U) != 0; }
  /// The straight move from this cell to its neighbour in direction d is clear.
  bool moves(int cell, int d) const {
    return (bits_[static_cast<std::size_t>(cell)] & (2U << d)) != 0;
  }
  /// Any cell the disk fits at rest.
  bool any() const { return any_; }

 private:
  std::vector<std::uint8_t> bits_;  // bit 0: rests, bit 1 + d: moves in direction d
  bool any_ = false;
};

}  // namespace mapfkc
