// The static map as a disk of radius r sees it: where it may rest and which
// one-cell moves keep it clear of blocked cells and inside the map
// (format's DiskFit, formats.md "World conventions"). For r <= 0.5 that is
// just the passable cells; larger disks also need room around them. Its
// connected parts tell, before any search, which goals a start can never
// reach.
#pragma once

#include <cstdint>
#include <vector>

#include "mapfkc/format/disk_fit.hpp"
#include "mapfkc/format/grid.hpp"

namespace mapfkc::planner {

class FreeSpace {
 public:
  FreeSpace(const Grid& grid, double radius_m);

  /// A disk resting at the centre of this cell overlaps no blocked cell.
  bool rest_free(int cell) const { return fit_.rests(cell); }
  /// The straight move from this cell to its neighbour in `dir` is clear.
  bool move_free(int cell, int dir) const { return fit_.moves(cell, dir); }
  /// The disk can get from resting at `from` to resting at `to` in the
  /// static map (moves at rest between neighbours; any faster motion also
  /// passes through such moves' cells).
  bool connected(int from, int to) const {
    const std::int32_t part = part_[static_cast<std::size_t>(from)];
    return part >= 0 && part == part_[static_cast<std::size_t>(to)];
  }

 private:
  void label_parts(const Grid& grid);

  DiskFit fit_;
  std::vector<std::int32_t> part_;  // connected part of a rest-free cell, else -1
};

}  // namespace mapfkc::planner
