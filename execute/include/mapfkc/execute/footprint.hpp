// The tiles a disk covers: the resources of the executor's order
// (executor.hpp). A disk covers a tile while it overlaps the tile's
// interior, i.e. while its centre is closer than r to the closed square.
//
// The tiles are the grid's cells for r <= 0.5: a move between two centres
// then covers exactly those two cells, as the planner's sweep
// (planner/sweep.hpp, reach 2r) makes a move of such a disk unavailable
// to rest on exactly those two cells. For r > 0.5 each cell is split into
// 2 x 2 half-cells: the safety argument holds for any tiling, and with
// whole cells two disks resting two cells apart (collision-free for any
// r < 1) would both cover the cell between them and could never pass each
// other; with half-cells they cover disjoint tiles. The reach-2r geometry
// is not used for the order itself: at rest it agrees with disk-versus-
// square overlap on the 3 x 3 neighbourhood for r < 1, but mid-move a
// disk can overlap a cell whose centre stays farther than 2r (and the
// reverse), and only the overlap gives the proof.
#pragma once

#include <utility>
#include <vector>

#include "mapfkc/format/grid.hpp"

namespace mapfkc::execute {

class Tiling {
 public:
  Tiling(const Grid& grid, double radius_m);

  int per_cell() const { return per_cell_; }  // tiles along a cell's side
  int count() const { return columns_ * rows_; }
  Cell cell_of(int tile) const {
    return {(tile % columns_) / per_cell_, (tile / columns_) / per_cell_};
  }

  /// Appends the tiles whose interior the disk overlaps while its centre
  /// goes straight from a to b (a == b: at rest), sorted, inside the map.
  void covered(Point a, Point b, std::vector<int>& out) const;

  /// For a straight axis-aligned move from a to b, the fractions (u_in,
  /// u_out) of the way at which the disk starts and stops overlapping the
  /// tile; clamped to [0, 1].
  std::pair<double, double> cover_span(Point a, Point b, int tile) const;

 private:
  double lo_x(int tx) const { return tx * size_ - 0.5; }
  double lo_y(int ty) const { return ty * size_ - 0.5; }

  double radius_;
  int per_cell_;
  double size_;  // m, a tile's side
  int columns_;
  int rows_;
};

}  // namespace mapfkc::execute
