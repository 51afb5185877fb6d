// The exact curves of a velocity-profile chart, from an agent's states
// (formats.md, "Plan"): speed is piecewise linear with a vertex at every
// state; acceleration is piecewise constant, (v1 − v0)/(t1 − t0) per
// segment, with an infinite spike at a speed jump (two states at one time).
#pragma once

#include <cstddef>
#include <vector>

#include "mapfkc/format/plan.hpp"

namespace mapfkc::render {

struct SeriesPoint {
  double t = 0.0;
  double value = 0.0;
};

/// A speed jump: an instantaneous change at `t`, up (+1) or down (-1).
struct Jump {
  double t = 0.0;
  int sign = 0;
};

/// Speed against time: the states' (t, v) in order, then held at the last
/// speed until `t_end`. Segments whose time runs backwards are left out.
std::vector<SeriesPoint> speed_series(const PlanAgent& agent, double t_end);

struct AccelerationSeries {
  std::vector<SeriesPoint> steps;  // a step function: pairs of points per segment
  std::vector<Jump> jumps;
};
/// Acceleration against time, 0 after the last state until `t_end`.
AccelerationSeries acceleration_series(const PlanAgent& agent, double t_end);

/// Speed and acceleration at `t` (the segment holding t; 0 outside the plan).
double speed_at(const PlanAgent& agent, double t);
double acceleration_at(const PlanAgent& agent, double t);

/// The plan indices of the `count` agents with the latest last state (ties:
/// smaller id first), listed by id.
std::vector<std::size_t> longest_plans(const Plan& plan, std::size_t count);

}  // namespace mapfkc::render
