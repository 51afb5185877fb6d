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

/// The agent at `t` on `piece` (t >= piece.t_begin), into out[0..3].
void pose_into(const Piece& piece, const std::vector<State>& states, double t, double* out) {
  const Pose pose = pose_on(piece, states, t);
  out[0] = pose.x;
  out[1] = pose.y;
  out[2] = pose.heading_deg;
  out[3] = pose.v;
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
      if (any_begun) pose_into(begun, agent.states, t, &out[(k * agents + i) * kSampleFields]);
    }
  }
}

}  // namespace mapfkc::validator
