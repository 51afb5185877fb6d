#include "motion_sampler.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc::render {
namespace {

/// The signed smaller angle from `from` to `to`, in (-180, 180].
double turn_angle_deg(double from, double to) {
  double d = std::fmod(to - from, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

AgentPose parked_at(const State& s) { return {true, s.x, s.y, s.heading_deg, s.v}; }

}  // namespace

AgentPose pose_between(const State& a, const State& b, double t) {
  const double duration = b.t - a.t;
  const double tau = std::clamp(t - a.t, 0.0, duration);
  const double fraction = duration > 0.0 ? tau / duration : 1.0;
  const double v = a.v + (b.v - a.v) * fraction;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  if (dx == 0.0 && dy == 0.0) {
    double heading = a.heading_deg + turn_angle_deg(a.heading_deg, b.heading_deg) * fraction;
    heading = std::fmod(heading + 360.0, 360.0);
    return {true, a.x, a.y, heading, v};
  }
  // Distance travelled as the fraction of the whole segment's distance.
  const double acceleration = duration > 0.0 ? (b.v - a.v) / duration : 0.0;
  const double travelled = a.v * tau + 0.5 * acceleration * tau * tau;
  const double total = a.v * duration + 0.5 * acceleration * duration * duration;
  const double along = total > 0.0 ? std::clamp(travelled / total, 0.0, 1.0) : fraction;
  return {true, a.x + dx * along, a.y + dy * along, a.heading_deg, v};
}

MotionSampler::MotionSampler(const Plan& plan)
    : plan_(plan), segment_(plan.agents.size(), 0), poses_(plan.agents.size()) {}

const std::vector<AgentPose>& MotionSampler::sample(double t) {
  t_ = t;
  for (std::size_t i = 0; i < plan_.agents.size(); ++i) {
    const std::vector<State>& states = plan_.agents[i].states;
    if (states.empty() || t < states.front().t) {
      poses_[i] = AgentPose{};
      continue;
    }
    if (t >= states.back().t) {
      poses_[i] = parked_at(states.back());
      continue;
    }
    // Back first, then forward: afterwards states[k].t <= t < states[k+1].t.
    std::size_t& k = segment_[i];
    k = std::min(k, states.size() - 2);
    while (k > 0 && states[k].t > t) --k;
    while (k + 1 < states.size() - 1 && states[k + 1].t <= t) ++k;
    poses_[i] = pose_between(states[k], states[k + 1], t);
  }
  return poses_;
}

void MotionSampler::trail(std::size_t agent, double t_from, std::vector<TrailPoint>& out) const {
  out.clear();
  const AgentPose& now = poses_[agent];
  if (!now.present) return;
  const std::vector<State>& states = plan_.agents[agent].states;
  t_from = std::max(t_from, states.front().t);
  // The newest state at or before t_, then back over the window.
  std::size_t k = t_ >= states.back().t ? states.size() - 1 : segment_[agent];
  std::size_t first = k;
  while (first > 0 && states[first].t > t_from) --first;
  if (states[first].t < t_from && first + 1 < states.size()) {
    const AgentPose tail = pose_between(states[first], states[first + 1], t_from);
    out.push_back({tail.x, tail.y, t_from});
  }
  for (std::size_t j = first; j <= k; ++j) {
    if (states[j].t >= t_from && states[j].t < t_)
      out.push_back({states[j].x, states[j].y, states[j].t});
  }
  out.push_back({now.x, now.y, t_});
}

double plan_start_s(const Plan& plan) {
  double start = 0.0;
  bool any = false;
  for (const PlanAgent& agent : plan.agents) {
    if (agent.states.empty()) continue;
    start = any ? std::min(start, agent.states.front().t) : agent.states.front().t;
    any = true;
  }
  return start;
}

double plan_end_s(const Plan& plan) {
  double end = 0.0;
  for (const PlanAgent& agent : plan.agents) {
    if (!agent.states.empty()) end = std::max(end, agent.states.back().t);
  }
  return end;
}

}  // namespace mapfkc::render
