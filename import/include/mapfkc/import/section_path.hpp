// A continuous-time path given as consecutive straight sections (any-angle
// moves at constant speed, waits, in-place rotations), as Continuous-CBS and
// AA-SIPP-m log it, written as mapfkc states: speed jumps at starts and stops,
// turns in the in-place sections or, where there is none, instant
// (formats.md, "Speed jump" and "Instant turn").
#pragma once

#include <optional>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::import {

/// One section: from `from` to `to` in `duration_s` seconds; `from == to` is
/// a wait or an in-place rotation.
struct Section {
  Point from;
  Point to;
  double duration_s = 0.0;  // > 0 for a move, >= 0 otherwise
};

/// The heading of travel from `a` to `b` in mapfkc's convention (degrees,
/// 0 = +x, 90 = +y); `a != b`.
double travel_heading(Point a, Point b);

/// Converts a heading given counter-clockwise from +x with y pointing up
/// (the convention of the XML planners) into mapfkc's, in [0, 360).
double heading_from_y_up(double degrees_ccw);

/// The states of consecutive sections (each starts where the one before
/// ends), from t = 0. The agent faces `start_heading` (else its first move)
/// at the start. Every move runs at its own speed length/duration; an
/// in-place section turns the agent towards its next move (towards
/// `final_heading`, when given, after the last move); a move whose direction
/// differs from the current heading with no in-place section before it
/// turns instantly. Consecutive moves in one direction at one speed are not
/// broken by a stop.
std::vector<State> section_states(const std::vector<Section>& sections,
                                  std::optional<double> start_heading,
                                  std::optional<double> final_heading);

}  // namespace mapfkc::import
