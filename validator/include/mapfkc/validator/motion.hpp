// An agent's motion re-derived from its plan states as pieces on which it
// follows one constant-acceleration law (formats.md, "Plan": move, wait/turn,
// parked after the last state). The collision and obstacle checks work on
// these pieces only.
#pragma once

#include <limits>
#include <utility>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/model.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::validator {

inline constexpr double kForever = std::numeric_limits<double>::infinity();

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

/// The limits one agent is judged against: its model, overridden by options.
struct AgentLimits {
  Model model;
  double tolerance = 1e-6;
};

/// The pieces of every agent in plan order, each agent's in time order, ending
/// with its parked piece. Segments of no duration (speed jumps, instant turns)
/// and segments with time going backwards give no piece. A segment whose
/// length does not match its speeds is stretched to join its two states, so
/// that the path stays continuous for the geometric checks.
std::vector<Piece> build_pieces(const Plan& plan, const std::vector<AgentLimits>& limits);

}  // namespace mapfkc::validator
