// Agent–obstacle checks: the disk swept along each piece against every
// blocked cell (an axis-aligned unit square) and the map's border, exactly
// (segment-versus-square distance), with the time of first contact
// (formats.md, "World conventions" and "Feasibility").
#pragma once

#include <optional>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/validator/motion.hpp"

namespace mapfkc::validator {

/// The closest approach of a segment to the square of a cell.
struct SquareDistance {
  double distance = 0.0;  // m, 0 when they intersect
  double s = 0.0;         // the segment parameter where it is attained
};
/// The segment is from + direction · s for s in [s_lo, s_hi].
SquareDistance segment_square_distance(Point from, double dir_x, double dir_y, double s_lo,
                                       double s_hi, Cell cell);

struct ObstacleHit {
  double t = 0.0;             // first contact, s
  Cell cell;                  // the blocked cell touched first
  double min_distance = 0.0;  // closest approach of the centre to that cell, m
  Point at;                   // the centre at first contact
};

/// The first blocked cell the piece's disk overlaps (distance < r − ε), if any.
std::optional<ObstacleHit> first_obstacle_hit(const Piece& piece, const Grid& grid,
                                              double tolerance);

struct BorderHit {
  double t = 0.0;          // when the disk first leaves the map, s
  double overshoot = 0.0;  // how far the disk reaches beyond the border, m
  Point at;                // the centre at that time
};

/// Whether the piece's disk leaves the map [−0.5, W − 0.5] × [−0.5, H − 0.5].
std::optional<BorderHit> first_border_hit(const Piece& piece, const Grid& grid, double tolerance);

/// `value` clamped to [lo, hi] and truncated to an int; NaN gives lo.
int clamped_int(double value, int lo, int hi);

}  // namespace mapfkc::validator
