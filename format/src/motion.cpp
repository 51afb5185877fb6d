#include "mapfkc/format/motion.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc {

Point MotionPiece::at(double t) const {
  if (in_place()) return origin;
  const double s = arc(t - t_begin);
  return {origin.x + dir_x * s, origin.y + dir_y * s};
}

std::pair<double, double> MotionPiece::arc_range() const {
  if (in_place() || t_end == kForever) return {0.0, 0.0};
  const double duration = t_end - t_begin;
  double lo = std::min(0.0, arc(duration));
  double hi = std::max(0.0, arc(duration));
  if (c2 != 0.0) {
    const double turning = -c1 / (2.0 * c2);
    if (turning > 0.0 && turning < duration) {
      lo = std::min(lo, arc(turning));
      hi = std::max(hi, arc(turning));
    }
  }
  return {lo, hi};
}

double MotionPiece::time_at_arc(double s) const {
  if (!(s > 0.0)) return t_begin;
  const double duration = t_end - t_begin;
  const double root = std::sqrt(std::max(0.0, c1 * c1 + 4.0 * c2 * s));
  const double denominator = c1 + root;
  // Not positive: the piece is in place, it never covers s.
  if (!(denominator > 0.0)) return t_begin + duration;
  // Past the reach of a piece braking to rest the root is 0 and the time
  // 2 s / c1 is past its end.
  return t_begin + std::min(duration, 2.0 * s / denominator);
}

MotionPiece segment_piece(const State& a, const State& b) {
  MotionPiece piece;
  piece.t_begin = a.t;
  piece.t_end = b.t;
  piece.origin = {a.x, a.y};
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length = length_of(dx, dy);
  if (length == 0.0) return piece;
  piece.dir_x = dx / length;
  piece.dir_y = dy / length;
  const double duration = b.t - a.t;
  const double by_speeds = 0.5 * (a.v + b.v) * duration;
  if (by_speeds > 0.0) {
    // Exactly the kinematic law when the length matches the speeds.
    const double scale = length / by_speeds;
    piece.c1 = a.v * scale;
    piece.c2 = 0.5 * (b.v - a.v) / duration * scale;
  } else {
    piece.c1 = length / duration;
  }
  return piece;
}

double turn_angle_deg(double from, double to) {
  double d = std::fmod(to - from, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

double normalized_heading(double degrees) {
  constexpr double kWholeTurnEps = 1e-9;
  double h = std::fmod(degrees, 360.0);
  if (h < 0.0) h += 360.0;
  return h >= 360.0 - kWholeTurnEps ? 0.0 : h;
}

Pose pose_on(const MotionPiece& piece, double heading_from, double heading_to, double t) {
  const double t_on = std::min(t, piece.t_end);
  const double tau = t_on - piece.t_begin;
  const Point p = piece.at(t_on);
  Pose pose{p.x, p.y, heading_from, 0.0};
  if (!piece.in_place()) {
    pose.v = piece.c1 + 2.0 * piece.c2 * tau;
  } else if (piece.t_end != kForever) {
    const double fraction = tau / (piece.t_end - piece.t_begin);
    pose.heading_deg += turn_angle_deg(heading_from, heading_to) * fraction;
    pose.heading_deg = std::fmod(pose.heading_deg + 360.0, 360.0);
  }
  return pose;
}

Pose pose_between(const State& a, const State& b, double t) {
  return pose_on(segment_piece(a, b), a.heading_deg, b.heading_deg, t);
}

}  // namespace mapfkc
