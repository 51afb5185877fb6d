#include "synthetic_plan.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mapfkc::test {
namespace {

std::vector<int> aisle_rows(const Grid& grid) {
  std::vector<int> rows;
  for (int y = 0; y < grid.height(); ++y) {
    bool free = true;
    for (int x = 0; x < grid.width() && free; ++x) free = grid.passable(x, y);
    if (free) rows.push_back(y);
  }
  return rows;
}

/// Appends a rest-to-rest move along x from the last state, by `distance`
/// (signed), at the model's limits (triangular when too short to cruise).
void move_along_x(std::vector<State>& states, double distance, const Model& model) {
  const State start = states.back();
  const double a = *model.a_max;
  const double d = *model.d_max;
  const double length = std::abs(distance);
  const double sign = distance > 0 ? 1.0 : -1.0;
  // Peak speed: reach v_max if length allows, else the triangle's apex.
  const double v = std::min(model.v_max, std::sqrt(2.0 * length * a * d / (a + d)));
  const double accel_len = v * v / (2 * a);
  const double decel_len = v * v / (2 * d);
  const double cruise_len = length - accel_len - decel_len;
  double t = start.t + v / a;
  double x = start.x + sign * accel_len;
  states.push_back({t, x, start.y, start.heading_deg, v});
  if (cruise_len > 1e-9) {
    t += cruise_len / v;
    x += sign * cruise_len;
    states.push_back({t, x, start.y, start.heading_deg, v});
  }
  states.push_back({t + v / d, start.x + distance, start.y, start.heading_deg, 0.0});
}

/// A 180° turn in place, as two 90° turns.
void turn_around(std::vector<State>& states, const Model& model) {
  State s = states.back();
  for (int k = 0; k < 2; ++k) {
    s.t += model.turn_time_s;
    s.heading_deg = std::fmod(s.heading_deg + 90.0, 360.0);
    states.push_back(s);
  }
}

}  // namespace

Plan aisle_plan(const MapRef& map, std::size_t agents, double duration_s, const Model& model) {
  Plan plan;
  plan.map = map;
  plan.model = model;
  plan.planner = Json{{"algorithm", "synthetic aisle shuttles"}};
  const std::vector<int> rows = aisle_rows(map.grid);
  if (rows.empty() || agents == 0) return plan;
  const std::size_t per_row = (agents + rows.size() - 1) / rows.size();
  const int width = map.grid.width();
  const int spacing = std::max(2, width / static_cast<int>(per_row));
  const double shuttle = std::max(1, spacing - 2);
  int id = 0;
  for (std::size_t r = 0; r < rows.size() && static_cast<std::size_t>(id) < agents; ++r) {
    for (std::size_t j = 0; j < per_row && static_cast<std::size_t>(id) < agents; ++j) {
      const int x0 = static_cast<int>(j) * spacing;
      if (x0 + shuttle >= width) break;
      PlanAgent agent;
      agent.id = id++;
      const double wait = static_cast<double>(r % 4);
      agent.states.push_back({0.0, double(x0), double(rows[r]), 0.0, 0.0});
      if (wait > 0) agent.states.push_back({wait, double(x0), double(rows[r]), 0.0, 0.0});
      double direction = 1.0;
      while (agent.states.back().t < duration_s) {
        move_along_x(agent.states, direction * shuttle, model);
        turn_around(agent.states, model);
        direction = -direction;
      }
      agent.goal = {agent.states.back().x, agent.states.back().y};
      agent.start = Point{double(x0), double(rows[r])};
      plan.agents.push_back(std::move(agent));
    }
  }
  return plan;
}

}  // namespace mapfkc::test
