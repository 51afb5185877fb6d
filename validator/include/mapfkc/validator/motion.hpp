// An agent's motion re-derived from its plan states as pieces on which it
// follows one constant-acceleration law (formats.md, "Plan": move, wait/turn,
// parked after the last state). The collision and obstacle checks work on
// these pieces only, and every other part that asks where an agent is (the
// sampler, the renderer, the heatmap) evaluates the same pieces here.
#pragma once

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/model.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::validator {

inline constexpr double kForever = std::numeric_limits<double>::infinity();

/// The length of (dx, dy); plain sqrt, which is much faster than std::hypot
/// and exact enough for coordinates of any map.
inline double length_of(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

struct Box {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
};

/// On [t_begin, t_end] the centre is origin + direction · s(τ), with the arc
/// length s(τ) = c1 τ + c2 τ² and τ = t − t_begin. In place: direction (0, 0).
struct Piece {
  double t_begin = 0.0;  // s
  double t_end = 0.0;    // s; kForever for the parked piece
  Point origin;          // m
  double dir_x = 0.0;    // unit travel direction
  double dir_y = 0.0;
  double c1 = 0.0;  // m/s
  double c2 = 0.0;  // m/s², half the acceleration
  double radius_m = 0.0;
  int agent = 0;  // index into Plan::agents
  int state = 0;  // index of the state that begins the piece
  Box box;        // the disk's bounding box over the whole piece

  bool in_place() const { return dir_x == 0.0 && dir_y == 0.0; }
  double arc(double tau) const { return (c1 + c2 * tau) * tau; }
  Point at(double t) const;
  /// The arc lengths reached on [t_begin, t_end]: [s_min, s_max].
  std::pair<double, double> arc_range() const;
};

/// The piece between states a and b (b.t > a.t): constant acceleration from
/// a.v to b.v, stretched to end at b when the segment's length does not match
/// its speeds (an inconsistent plan still moves continuously); in place when
/// the positions are equal. Its radius, agent, state and box are left unset.
Piece segment_piece(const State& a, const State& b);

/// The signed smaller angle from `from` to `to` in degrees, in (-180, 180]:
/// the way a turn in place goes.
double turn_angle_deg(double from, double to);

/// Where an agent is at one time and how fast it goes.
struct Pose {
  double x = 0.0;  // m
  double y = 0.0;  // m
  double heading_deg = 0.0;
  double v = 0.0;  // m/s, the rate of the motion along the piece (0 in place)
};

/// The pose at `t` (>= piece.t_begin) on `piece`, one of the pieces of an
/// agent whose states are `states`: along a move the position of the piece's
/// law, its derivative as the speed and the heading of the piece's first
/// state; in place speed 0 and the heading turned by the smaller angle to the
/// next state's at a constant rate over the piece (the parked piece keeps the
/// last state's). A piece that ended before `t`, which only plans with time
/// going backwards leave, holds its end.
Pose pose_on(const Piece& piece, const std::vector<State>& states, double t);

/// The pose at `t` on the segment from `a` to `b` (a.t <= t <= b.t, b.t >
/// a.t): pose_on of segment_piece(a, b), the same arithmetic, bit for bit.
Pose pose_between(const State& a, const State& b, double t);

/// The pose after the last state: there, at rest, forever.
inline Pose parked_at(const State& last) { return {last.x, last.y, last.heading_deg, 0.0}; }

/// The limits one agent is judged against: its model, overridden by options.
struct AgentLimits {
  Model model;
  double tolerance = 1e-6;
};

/// One agent's pieces in order of start time, computed from its states as
/// they are needed, so that a sweep over a long plan holds only the pieces
/// in progress. Segments of no duration (speed jumps, instant turns) and
/// segments with time going backwards give no piece; the last piece is the
/// parked one. A segment whose length does not match its speeds is
/// stretched to join its two states, so that the path stays continuous for
/// the geometric checks.
class AgentPieces {
 public:
  AgentPieces(const PlanAgent& agent, int agent_index, double radius_m);

  bool done() const { return done_; }
  const Piece& current() const { return current_; }
  void advance();

 private:
  /// The next piece by state order; false after the parked one.
  bool next_from_states(Piece& out);

  const std::vector<State>* states_;
  int agent_;
  double radius_;
  std::size_t segment_ = 0;  // the next segment to look at
  bool parked_given_ = false;
  // Only where time goes backwards: the pieces made up front, sorted by start.
  std::vector<Piece> sorted_;
  std::size_t sorted_next_ = 0;
  bool use_sorted_ = false;
  bool done_ = false;
  Piece current_;
};

/// Every agent's pieces, in plan order (for tests and tools; the validator
/// itself walks AgentPieces).
std::vector<Piece> build_pieces(const Plan& plan, const std::vector<AgentLimits>& limits);

}  // namespace mapfkc::validator
