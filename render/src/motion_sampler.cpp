#include "motion_sampler.hpp"

#include <algorithm>

namespace mapfkc::render {
namespace {

AgentPose present(const Pose& pose) { return {true, pose.x, pose.y, pose.heading_deg, pose.v}; }

bool time_goes_backwards(const std::vector<State>& states) {
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    if (states[k + 1].t < states[k].t) return true;
  }
  return false;
}

}  // namespace

MotionSampler::MotionSampler(const Plan& plan)
    : plan_(plan),
      segment_(plan.agents.size(), 0),
      unordered_(plan.agents.size()),
      poses_(plan.agents.size()) {
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    if (!time_goes_backwards(plan.agents[i].states)) continue;
    validator::AgentPieces pieces(plan.agents[i], static_cast<int>(i), 0.0);
    for (; !pieces.done(); pieces.advance()) unordered_[i].push_back(pieces.current());
  }
}

const std::vector<AgentPose>& MotionSampler::sample(double t) {
  t_ = t;
  for (std::size_t i = 0; i < plan_.agents.size(); ++i) {
    const std::vector<State>& states = plan_.agents[i].states;
    if (!unordered_[i].empty()) {
      // The latest piece begun by t, as sample_plan walks them.
      const std::vector<validator::Piece>& pieces = unordered_[i];
      const auto after = std::upper_bound(
          pieces.begin(), pieces.end(), t,
          [](double time, const validator::Piece& piece) { return time < piece.t_begin; });
      if (after == pieces.begin()) {
        poses_[i] = AgentPose{};
      } else {
        const validator::Piece& piece = *(after - 1);
        segment_[i] = static_cast<std::size_t>(piece.state);
        poses_[i] = present(validator::pose_on(piece, states, t));
      }
      continue;
    }
    if (states.empty() || t < states.front().t) {
      poses_[i] = AgentPose{};
      continue;
    }
    if (t >= states.back().t) {
      poses_[i] = present(parked_at(states.back()));
      continue;
    }
    // Back first, then forward: afterwards states[k].t <= t < states[k+1].t.
    std::size_t& k = segment_[i];
    k = std::min(k, states.size() - 2);
    while (k > 0 && states[k].t > t) --k;
    while (k + 1 < states.size() - 1 && states[k + 1].t <= t) ++k;
    poses_[i] = present(pose_between(states[k], states[k + 1], t));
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
  if (states[first].t < t_from && first + 1 < states.size() &&
      states[first + 1].t > states[first].t) {
    const Pose tail = pose_between(states[first], states[first + 1], t_from);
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
