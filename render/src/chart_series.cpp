#include "chart_series.hpp"

#include <algorithm>
#include <numeric>

namespace mapfkc::render {
namespace {

/// Index k of the segment with states[k].t <= t < states[k+1].t, or the
/// state count when t is outside the plan's time.
std::size_t segment_at(const std::vector<State>& states, double t) {
  if (states.size() < 2 || t < states.front().t || t >= states.back().t) return states.size();
  const auto after = std::upper_bound(states.begin(), states.end(), t,
                                      [](double time, const State& s) { return time < s.t; });
  return static_cast<std::size_t>(after - states.begin()) - 1;
}

}  // namespace

std::vector<SeriesPoint> speed_series(const PlanAgent& agent, double t_end) {
  std::vector<SeriesPoint> points;
  for (const State& s : agent.states) {
    if (!points.empty() && s.t < points.back().t) continue;
    points.push_back({s.t, s.v});
  }
  if (!points.empty() && t_end > points.back().t) points.push_back({t_end, points.back().value});
  return points;
}

AccelerationSeries acceleration_series(const PlanAgent& agent, double t_end) {
  AccelerationSeries series;
  const std::vector<State>& states = agent.states;
  for (std::size_t k = 0; k + 1 < states.size(); ++k) {
    const State& a = states[k];
    const State& b = states[k + 1];
    if (b.t > a.t) {
      const double acceleration = (b.v - a.v) / (b.t - a.t);
      series.steps.push_back({a.t, acceleration});
      series.steps.push_back({b.t, acceleration});
    } else if (b.t == a.t && b.v != a.v) {
      series.jumps.push_back({a.t, b.v > a.v ? 1 : -1});
    }
  }
  if (!states.empty() && t_end > states.back().t) {
    series.steps.push_back({states.back().t, 0.0});
    series.steps.push_back({t_end, 0.0});
  }
  return series;
}

double speed_at(const PlanAgent& agent, double t) {
  const std::vector<State>& states = agent.states;
  const std::size_t k = segment_at(states, t);
  if (k >= states.size()) return states.empty() || t < states.front().t ? 0.0 : states.back().v;
  const State& a = states[k];
  const State& b = states[k + 1];
  return b.t > a.t ? a.v + (b.v - a.v) * (t - a.t) / (b.t - a.t) : b.v;
}

double acceleration_at(const PlanAgent& agent, double t) {
  const std::vector<State>& states = agent.states;
  const std::size_t k = segment_at(states, t);
  if (k >= states.size()) return 0.0;
  const State& a = states[k];
  const State& b = states[k + 1];
  return b.t > a.t ? (b.v - a.v) / (b.t - a.t) : 0.0;
}

std::vector<std::size_t> longest_plans(const Plan& plan, std::size_t count) {
  std::vector<std::size_t> order(plan.agents.size());
  std::iota(order.begin(), order.end(), 0);
  auto end_of = [&](std::size_t i) { return arrival_time(plan.agents[i]); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (end_of(a) != end_of(b)) return end_of(a) > end_of(b);
    return plan.agents[a].id < plan.agents[b].id;
  });
  order.resize(std::min(count, order.size()));
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return plan.agents[a].id < plan.agents[b].id; });
  return order;
}

}  // namespace mapfkc::render
