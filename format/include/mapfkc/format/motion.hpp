// The plan's motion law (formats.md, "Plan"): where an agent is between two
// of its states, and how it turns. It is part of the format, so that every
// part that places agents (the validator's checks, the renderer, the
// sampler, the executor reading its source) uses this one definition.
#pragma once

#include <cmath>
#include <limits>
#include <utility>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc {

inline constexpr double kForever = std::numeric_limits<double>::infinity();

/// The length of (dx, dy); plain sqrt, which is much faster than std::hypot
/// and exact enough for coordinates of any map.
inline double length_of(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

/// One constant-acceleration piece of motion: on [t_begin, t_end] the centre
/// is origin + direction · s(τ), with the arc length s(τ) = c1 τ + c2 τ² and
/// τ = t − t_begin. In place: direction (0, 0).
struct MotionPiece {
  double t_begin = 0.0;  // s
  double t_end = 0.0;    // s; kForever for the parked piece
  Point origin;          // m
  double dir_x = 0.0;    // unit travel direction
  double dir_y = 0.0;
  double c1 = 0.0;  // m/s
  double c2 = 0.0;  // m/s², half the acceleration

  bool in_place() const { return dir_x == 0.0 && dir_y == 0.0; }
  double arc(double tau) const { return (c1 + c2 * tau) * tau; }
  Point at(double t) const;
  /// The arc lengths reached on [t_begin, t_end]: [s_min, s_max].
  std::pair<double, double> arc_range() const;
  /// The time at which a piece whose speed c1 + 2 c2 τ stays >= 0 has
  /// covered arc s, clamped to the piece: t_begin for s <= 0, the end for s
  /// past it. The root of c1 τ + c2 τ² = s in the form 2 s / (c1 +
  /// √(c1² + 4 c2 s)), which stays exact as c2 goes to 0 and for braking.
  double time_at_arc(double s) const;
};

/// The piece between states a and b (b.t > a.t): constant acceleration from
/// a.v to b.v, stretched to end at b when the segment's length does not match
/// its speeds (an inconsistent plan still moves continuously); in place when
/// the positions are equal.
MotionPiece segment_piece(const State& a, const State& b);

/// The signed smaller angle from `from` to `to` in degrees, in (-180, 180]:
/// the way a turn in place goes.
double turn_angle_deg(double from, double to);

/// `degrees` as a heading in [0, 360); within 1e-9 of a whole turn it is 0,
/// so that a heading summed from turns or computed by atan2 reads as the one
/// it is.
double normalized_heading(double degrees);

/// Where an agent is at one time and how fast it goes.
struct Pose {
  double x = 0.0;  // m
  double y = 0.0;  // m
  double heading_deg = 0.0;
  double v = 0.0;  // m/s, the rate of the motion along the piece (0 in place)
};

/// The pose at `t` (>= piece.t_begin) on `piece`, which begins with heading
/// `heading_from` and ends with `heading_to`: along a move the position of
/// the piece's law, its derivative as the speed and heading_from; in place
/// speed 0 and the heading turned by the smaller angle to heading_to at a
/// constant rate over the piece (a parked piece keeps heading_from). A piece
/// that ended before `t`, which only plans with time going backwards leave,
/// holds its end.
Pose pose_on(const MotionPiece& piece, double heading_from, double heading_to, double t);

/// The pose at `t` on the segment from `a` to `b` (a.t <= t <= b.t, b.t >
/// a.t): pose_on of segment_piece(a, b), the same arithmetic, bit for bit.
Pose pose_between(const State& a, const State& b, double t);

/// The pose after the last state: there, at rest, forever.
inline Pose parked_at(const State& last) { return {last.x, last.y, last.heading_deg, 0.0}; }

}  // namespace mapfkc
