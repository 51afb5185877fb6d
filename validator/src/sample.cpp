#include "mapfkc/validator/sample.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "mapfkc/validator/motion.hpp"

namespace mapfkc::validator {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// The signed smaller angle from `from` to `to`, in (-180, 180].
double turn_angle_deg(double from, double to) {
  double d = std::fmod(to - from, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

/// The agent at `t` on `piece` (t >= piece.t_begin; a piece that ended
/// before t, which only plans with time going backwards leave, holds its end).
void pose_on(const Piece& piece, const std::vector<State>& states, double t, double* out) {
  const double tau = std::min(t, piece.t_end) - piece.t_begin;
  const Point p = piece.at(piece.t_begin + tau);
  const State& first = states[static_cast<std::size_t>(piece.state)];
  double heading = first.heading_deg;
  double speed = 0.0;
  if (!piece.in_place()) {
    speed = piece.c1 + 2.0 * piece.c2 * tau;
  } else if (piece.t_end != kForever) {
    const State& next = states[static_cast<std::size_t>(piece.state) + 1];
    const double fraction = tau / (piece.t_end - piece.t_begin);
    heading += turn_angle_deg(first.heading_deg, next.heading_deg) * fraction;
    heading = std::fmod(heading + 360.0, 360.0);
  }
  out[0] = p.x;
  out[1] = p.y;
  out[2] = heading;
  out[3] = speed;
}

}  // namespace

void sample_plan(const Plan& plan, std::span<const double> times, std::span<double> out) {
  const std::size_t agents = plan.agents.size();
  assert(out.size() == times.size() * agents * kSampleFields);
  std::fill(out.begin(), out.end(), kNan);
  // The times in increasing order (NaN times stay NaN rows).
  std::vector<std::size_t> order;
  order.reserve(times.size());
  for (std::size_t k = 0; k < times.size(); ++k)
    if (!std::isnan(times[k])) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });

  for (std::size_t i = 0; i < agents; ++i) {
    const PlanAgent& agent = plan.agents[i];
    AgentPieces pieces(agent, static_cast<int>(i), 0.0);
    // The latest piece begun by the current time; `pieces` holds the next.
    Piece begun;
    bool any_begun = false;
    for (std::size_t k : order) {
      const double t = times[k];
      for (; !pieces.done() && pieces.current().t_begin <= t; pieces.advance()) {
        begun = pieces.current();
        any_begun = true;
      }
      if (any_begun) pose_on(begun, agent.states, t, &out[(k * agents + i) * kSampleFields]);
    }
  }
}

}  // namespace mapfkc::validator
