// The plan's motion law (format/motion.hpp): the pose between two states,
// the turn in place, and the inverse of a piece's arc length.
#include <doctest/doctest.h>

#include <cmath>

#include "mapfkc/format/motion.hpp"

using namespace mapfkc;

TEST_CASE("pose_between: a move follows constant acceleration, not a straight line in time") {
  // From rest to 2 m/s over 2 s: a = 1, s(τ) = τ²/2, so 0.5 m at τ = 1 (not 1 m).
  const State a{1.0, 1.0, 1.0, 0.0, 0.0};
  const State b{3.0, 3.0, 1.0, 0.0, 2.0};
  const Pose p = pose_between(a, b, 2.0);
  CHECK(p.x == doctest::Approx(1.5));
  CHECK(p.y == doctest::Approx(1.0));
  CHECK(p.v == doctest::Approx(1.0));
  CHECK(p.heading_deg == 0.0);
  // Braking: 2 -> 0 m/s over 2 m going south (+y): s(1) = 2·1 − 1/2 = 1.5.
  const Pose q = pose_between({0, 4, 0, 90, 2}, {2, 4, 2, 90, 0}, 1.0);
  CHECK(q.x == doctest::Approx(4.0));
  CHECK(q.y == doctest::Approx(1.5));
  CHECK(q.heading_deg == 90.0);
  CHECK(q.v == doctest::Approx(1.0));
}

TEST_CASE("pose_between: an inconsistent segment is stretched, its speed the rate drawn") {
  // Speeds say 1 m, positions say 2 m: scaled, continuous at both ends, and
  // the speed is that of the stretched motion (2 m/s), not the states' 1 m/s.
  const State a{0, 0, 0, 0, 1};
  const State b{1, 2, 0, 0, 1};
  CHECK(pose_between(a, b, 0.5).x == doctest::Approx(1.0));
  CHECK(pose_between(a, b, 1.0).x == doctest::Approx(2.0));
  CHECK(pose_between(a, b, 0.5).v == doctest::Approx(2.0));
  // Speeds that cover no distance: uniform along the segment.
  const Pose still_speeds = pose_between({0, 0, 0, 0, 0}, {2, 1, 0, 0, 0}, 0.5);
  CHECK(still_speeds.x == doctest::Approx(0.25));
  CHECK(still_speeds.v == doctest::Approx(0.5));
}

TEST_CASE("pose_between: a turn in place goes the shorter way round, at rest") {
  const Pose p = pose_between({0, 2, 1, 350, 0}, {1, 2, 1, 30, 0}, 0.25);
  CHECK(p.heading_deg == doctest::Approx(0.0).epsilon(1e-9));
  const Pose q = pose_between({0, 2, 1, 0, 0}, {2, 2, 1, 270, 0}, 1.0);
  CHECK(q.heading_deg == doctest::Approx(315.0));
  CHECK(q.x == 2.0);
  // A wait whose states claim a speed: the agent does not move, so 0.
  CHECK(pose_between({0, 2, 1, 0, 0.5}, {2, 2, 1, 0, 0.5}, 1.0).v == 0.0);
  CHECK(parked_at({3, 2, 1, 90, 1}).v == 0.0);
  CHECK(parked_at({3, 2, 1, 90, 1}).heading_deg == 90.0);
}

TEST_CASE("turn_angle_deg: the signed smaller angle, 180 counted positive") {
  CHECK(turn_angle_deg(350, 10) == 20.0);
  CHECK(turn_angle_deg(10, 350) == -20.0);
  CHECK(turn_angle_deg(0, 180) == 180.0);
  CHECK(turn_angle_deg(180, 0) == 180.0);
  CHECK(turn_angle_deg(90, 90 + 720) == 0.0);
  CHECK(turn_angle_deg(-90, 90) == 180.0);
}

TEST_CASE("time_at_arc: the inverse of the piece's arc, clamped to the piece") {
  // From rest to 2 m/s over 2 s from t = 1: s(τ) = τ²/2.
  const MotionPiece up = segment_piece({1.0, 1.0, 1.0, 0.0, 0.0}, {3.0, 3.0, 1.0, 0.0, 2.0});
  CHECK(up.time_at_arc(0.5) == doctest::Approx(2.0));
  CHECK(up.time_at_arc(2.0) == doctest::Approx(3.0));
  CHECK(up.time_at_arc(0.0) == 1.0);
  CHECK(up.time_at_arc(-1.0) == 1.0);
  CHECK(up.time_at_arc(5.0) == 3.0);
  // Braking to rest, 2 -> 0 m/s over 2 m: s(τ) = 2τ − τ²/2, so 1.5 m at τ = 1;
  // past the end (where the discriminant is negative) the end.
  const MotionPiece down = segment_piece({0, 4, 0, 90, 2}, {2, 4, 2, 90, 0});
  CHECK(down.time_at_arc(1.5) == doctest::Approx(1.0));
  CHECK(down.time_at_arc(2.0) == doctest::Approx(2.0));
  CHECK(down.time_at_arc(2.5) == 2.0);
  // At a constant speed the plain ratio, exactly.
  const MotionPiece cruise = segment_piece({4, 0, 0, 0, 1}, {8, 4, 0, 0, 1});
  CHECK(cruise.time_at_arc(1.0) == 5.0);
  // Each time is where the arc reaches s, both ways round.
  for (int k = 1; k < 20; ++k) {
    const double s = 0.1 * k;
    CHECK(up.arc(up.time_at_arc(s) - up.t_begin) == doctest::Approx(s));
    CHECK(down.arc(down.time_at_arc(s) - down.t_begin) == doctest::Approx(s));
  }
}

TEST_CASE("time_at_arc: an inconsistent segment is timed by its stretched law") {
  // Speeds say 1 m, positions say 2 m: the law runs at 2 m/s, and so does its inverse.
  const MotionPiece stretched = segment_piece({0, 0, 0, 0, 1}, {1, 2, 0, 0, 1});
  CHECK(stretched.time_at_arc(1.0) == doctest::Approx(0.5));
  // Speeds that cover no distance: uniform.
  const MotionPiece still_speeds = segment_piece({0, 0, 0, 0, 0}, {2, 1, 0, 0, 0});
  CHECK(still_speeds.time_at_arc(0.25) == doctest::Approx(0.5));
  // In place it never covers any arc: its end.
  const MotionPiece wait = segment_piece({0, 2, 1, 0, 0}, {3, 2, 1, 90, 0});
  CHECK(wait.in_place());
  CHECK(wait.time_at_arc(0.5) == 3.0);
}
