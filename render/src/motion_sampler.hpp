// Each agent's pose at any real time, from the plan's states, by the plan's
// motion law (format/motion.hpp, pose_between: formats.md, "Plan"): constant
// acceleration along a move, heading turned by the smaller angle in place,
// absent before the first state, parked after the last.
#pragma once

#include <cstddef>
#include <vector>

#include "mapfkc/format/motion.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/validator/motion.hpp"

namespace mapfkc::render {

struct AgentPose {
  bool present = false;  // false before the agent's first state
  double x = 0.0;        // m
  double y = 0.0;        // m
  double heading_deg = 0.0;
  double v = 0.0;  // m/s
};

/// One point of a trail: where an agent was and when.
struct TrailPoint {
  double x = 0.0;  // m
  double y = 0.0;  // m
  double t = 0.0;  // s
};

/// Samples every agent of a plan at a sequence of times. Each agent keeps the
/// index of its current segment and moves it forward (or back) from the
/// previous call, so a frame costs O(agents + states passed), not a search
/// from the start. The results do not depend on the times asked before; they
/// are validator::sample_plan's, bit for bit (an agent whose times go
/// backwards, which no valid plan has, is looked up among its validator
/// pieces instead, as sample_plan orders them).
class MotionSampler {
 public:
  explicit MotionSampler(const Plan& plan);

  /// Poses of all agents at `t`, in plan order; valid until the next call.
  const std::vector<AgentPose>& sample(double t);

  /// The path of agent `agent` (plan order) over [t_from, t], oldest point
  /// first, ending at its pose at `t` as given by the last sample(t). Empty
  /// when the agent is absent. Costs O(states in the window).
  void trail(std::size_t agent, double t_from, std::vector<TrailPoint>& out) const;

 private:
  const Plan& plan_;
  std::vector<std::size_t> segment_;  // per agent: index k with states[k].t <= t < states[k+1].t
  // Per agent whose times go backwards: its pieces by start; empty for the others.
  std::vector<std::vector<validator::Piece>> unordered_;
  std::vector<AgentPose> poses_;
  double t_ = 0.0;
};

/// The time of the earliest first state and of the latest last state; both 0
/// for a plan without agents.
double plan_start_s(const Plan& plan);
double plan_end_s(const Plan& plan);

}  // namespace mapfkc::render
