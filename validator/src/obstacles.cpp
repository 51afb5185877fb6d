#include "mapfkc/validator/obstacles.hpp"

#include <algorithm>
#include <cmath>

#include "mapfkc/validator/polynomial.hpp"

namespace mapfkc::validator {

int clamped_int(double value, int lo, int hi) {
  if (!(value >= lo)) return lo;
  if (!(value <= hi)) return hi;
  return static_cast<int>(value);
}

namespace {

double point_square_distance(Point p, Cell cell) {
  const double dx = std::max(std::abs(p.x - cell.x) - 0.5, 0.0);
  const double dy = std::max(std::abs(p.y - cell.y) - 0.5, 0.0);
  return length_of(dx, dy);
}

Point along(Point from, double dir_x, double dir_y, double s) {
  return {from.x + dir_x * s, from.y + dir_y * s};
}

/// Narrows [lo, hi] of the segment parameter to the line's slab
/// lo_bound <= from + dir s <= hi_bound (Liang–Barsky); false if empty.
bool clip(double from, double dir, double lo_bound, double hi_bound, double& lo, double& hi) {
  if (dir == 0.0) return from >= lo_bound && from <= hi_bound;
  double a = (lo_bound - from) / dir;
  double b = (hi_bound - from) / dir;
  if (a > b) std::swap(a, b);
  lo = std::max(lo, a);
  hi = std::min(hi, b);
  return lo <= hi;
}

/// The first parameter of [a, b] at which `inside` holds, given that it
/// holds at b and not at a and flips once in between (a convex set).
template <class Inside>
double first_inside(double a, double b, Inside inside) {
  for (int i = 0; i < 100 && b - a > 0.0; ++i) {
    const double mid = a + 0.5 * (b - a);
    if (mid <= a || mid >= b) break;
    (inside(mid) ? b : a) = mid;
  }
  return b;
}

/// The position of the piece along one axis, minus `bound`, as a polynomial in τ.
Polynomial axis_offset(const Piece& piece, double origin, double dir, double bound) {
  Polynomial p;
  p.c[0] = origin - bound;
  p.c[1] = dir * piece.c1;
  p.c[2] = dir * piece.c2;
  return p;
}

/// The first τ at which the disk of a moving piece touches the cell, given
/// that it does somewhere (its closest approach sd is below rho).
double first_cell_contact(const Piece& piece, Cell cell, const SquareDistance& sd, double rho) {
  const auto [s_lo, s_hi] = piece.arc_range();
  auto inside = [&](double s) {
    return point_square_distance(along(piece.origin, piece.dir_x, piece.dir_y, s), cell) < rho;
  };
  // The distance to a convex set is convex along a line: the contact is one
  // interval of arc length around the closest approach.
  const double s_enter = inside(s_lo) ? s_lo : first_inside(s_lo, sd.s, inside);
  const double s_exit =
      inside(s_hi) ? s_hi : -first_inside(-s_hi, -sd.s, [&](double m) { return inside(-m); });
  if (inside(piece.arc(0.0))) return 0.0;
  Polynomial s;
  s.c[1] = piece.c1;
  s.c[2] = piece.c2;
  Polynomial enter = s;
  enter.c[0] -= s_enter;
  Polynomial exit = s;
  exit.c[0] -= s_exit;
  const double duration = piece.t_end - piece.t_begin;
  const auto within = negative_intervals(enter * exit, 0.0, duration);
  if (!within.empty()) return within[0].begin;
  Polynomial closest = s;
  closest.c[0] -= sd.s;
  return minimum(closest * closest, 0.0, duration).x;
}

}  // namespace

SquareDistance segment_square_distance(Point from, double dir_x, double dir_y, double s_lo,
                                       double s_hi, Cell cell) {
  double lo = s_lo;
  double hi = s_hi;
  if (clip(from.x, dir_x, cell.x - 0.5, cell.x + 0.5, lo, hi) &&
      clip(from.y, dir_y, cell.y - 0.5, cell.y + 0.5, lo, hi)) {
    return {0.0, lo};
  }
  // Apart, the closest pair is a segment end and the square, or a corner of
  // the square and the segment.
  SquareDistance best{point_square_distance(along(from, dir_x, dir_y, s_lo), cell), s_lo};
  auto consider = [&](double s) {
    const double d = point_square_distance(along(from, dir_x, dir_y, s), cell);
    if (d < best.distance) best = {d, s};
  };
  consider(s_hi);
  for (const double cx : {cell.x - 0.5, cell.x + 0.5}) {
    for (const double cy : {cell.y - 0.5, cell.y + 0.5}) {
      const double projection = (cx - from.x) * dir_x + (cy - from.y) * dir_y;
      consider(std::clamp(projection, s_lo, s_hi));
    }
  }
  return best;
}

std::optional<ObstacleHit> first_obstacle_hit(const Piece& piece, const Grid& grid,
                                              double tolerance) {
  const double rho = piece.radius_m - tolerance;
  if (!(rho > 0.0) || grid.width() == 0) return std::nullopt;
  const auto [s_lo, s_hi] = piece.arc_range();
  // Blocked cells exist only on the map: clip the path to it, grown by the radius.
  const double margin = piece.radius_m + 1.0;
  double lo = s_lo;
  double hi = s_hi;
  if (!clip(piece.origin.x, piece.dir_x, -0.5 - margin, grid.width() - 0.5 + margin, lo, hi) ||
      !clip(piece.origin.y, piece.dir_y, -0.5 - margin, grid.height() - 0.5 + margin, lo, hi)) {
    return std::nullopt;
  }
  // Along an axis the bounding box of the path holds only cells near it; a
  // slanted path is cut into short chunks so that its boxes stay close too.
  constexpr double kChunk = 2.0;
  const bool axis_aligned = piece.dir_x == 0.0 || piece.dir_y == 0.0;
  const int chunks = axis_aligned ? 1 : clamped_int(std::ceil((hi - lo) / kChunk), 1, 1 << 20);
  const bool moving = !piece.in_place() && piece.t_end != kForever;
  std::optional<ObstacleHit> first;
  for (int c = 0; c < chunks; ++c) {
    const double a = lo + (hi - lo) * c / chunks;
    const double b = c + 1 == chunks ? hi : lo + (hi - lo) * (c + 1) / chunks;
    const Point p = along(piece.origin, piece.dir_x, piece.dir_y, a);
    const Point q = along(piece.origin, piece.dir_x, piece.dir_y, b);
    const double r = piece.radius_m;
    const int x_lo = clamped_int(std::floor(std::min(p.x, q.x) - r - 0.5), 0, grid.width() - 1);
    const int x_hi = clamped_int(std::ceil(std::max(p.x, q.x) + r + 0.5), -1, grid.width() - 1);
    const int y_lo = clamped_int(std::floor(std::min(p.y, q.y) - r - 0.5), 0, grid.height() - 1);
    const int y_hi = clamped_int(std::ceil(std::max(p.y, q.y) + r + 0.5), -1, grid.height() - 1);
    for (int y = y_lo; y <= y_hi; ++y) {
      for (int x = x_lo; x <= x_hi; ++x) {
        if (grid.passable(x, y)) continue;
        // Cheap and exact rejection: the chunk's box misses the square grown by rho.
        if (x - 0.5 - rho >= std::max(p.x, q.x) || x + 0.5 + rho <= std::min(p.x, q.x) ||
            y - 0.5 - rho >= std::max(p.y, q.y) || y + 0.5 + rho <= std::min(p.y, q.y)) {
          continue;
        }
        const Cell cell{x, y};
        const SquareDistance near =
            segment_square_distance(piece.origin, piece.dir_x, piece.dir_y, a, b, cell);
        if (!(near.distance < rho)) continue;
        const SquareDistance sd =
            segment_square_distance(piece.origin, piece.dir_x, piece.dir_y, s_lo, s_hi, cell);
        const double tau = moving ? first_cell_contact(piece, cell, sd, rho) : 0.0;
        const double t = piece.t_begin + tau;
        if (!first || t < first->t) first = ObstacleHit{t, cell, sd.distance, piece.at(t)};
      }
    }
  }
  return first;
}

std::optional<BorderHit> first_border_hit(const Piece& piece, const Grid& grid, double tolerance) {
  const auto [s_lo, s_hi] = piece.arc_range();
  const Point p = along(piece.origin, piece.dir_x, piece.dir_y, s_lo);
  const Point q = along(piece.origin, piece.dir_x, piece.dir_y, s_hi);
  const double r = piece.radius_m;
  const double left = -0.5 + r;  // the centre's allowed range
  const double right = grid.width() - 0.5 - r;
  const double top = -0.5 + r;
  const double bottom = grid.height() - 0.5 - r;
  const double beyond[4] = {left - std::min(p.x, q.x), std::max(p.x, q.x) - right,
                            top - std::min(p.y, q.y), std::max(p.y, q.y) - bottom};
  const double overshoot = *std::max_element(std::begin(beyond), std::end(beyond));
  if (!(overshoot > tolerance)) return std::nullopt;
  double tau = 0.0;
  if (!piece.in_place() && piece.t_end != kForever) {
    const double duration = piece.t_end - piece.t_begin;
    const Polynomial below[4] = {
        axis_offset(piece, piece.origin.x, piece.dir_x, left - tolerance),
        Polynomial{} - axis_offset(piece, piece.origin.x, piece.dir_x, right + tolerance),
        axis_offset(piece, piece.origin.y, piece.dir_y, top - tolerance),
        Polynomial{} - axis_offset(piece, piece.origin.y, piece.dir_y, bottom + tolerance)};
    tau = duration;
    for (int side = 0; side < 4; ++side) {
      if (!(beyond[side] > tolerance)) continue;
      const auto out = negative_intervals(below[side], 0.0, duration);
      if (!out.empty()) tau = std::min(tau, out[0].begin);
    }
  }
  const double t = piece.t_begin + tau;
  return BorderHit{t, overshoot, piece.at(t)};
}

}  // namespace mapfkc::validator
