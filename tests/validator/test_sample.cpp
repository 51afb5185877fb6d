#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/validator/motion.hpp"
#include "mapfkc/validator/sample.hpp"

using namespace mapfkc;
using namespace mapfkc::validator;

namespace {

/// One agent of `states` on an embedded 10×10 free map.
Plan one_agent(std::vector<State> states) {
  Plan plan;
  plan.map.grid = Grid(std::vector<std::string>(10, std::string(10, '.')));
  PlanAgent agent;
  agent.goal = {states.back().x, states.back().y};
  agent.states = std::move(states);
  plan.agents.push_back(agent);
  return plan;
}

std::vector<double> sampled(const Plan& plan, const std::vector<double>& times) {
  std::vector<double> out(times.size() * plan.agents.size() * kSampleFields);
  sample_plan(plan, times, out);
  return out;
}

}  // namespace

TEST_CASE("sample: the spec's example at rest, accelerating, decelerating and parked") {
  const Plan plan = read_plan(std::string(MAPFKC_TEST_DATA) + "/validator/spec_example.json");
  // Given out of order: the rows follow the times as given.
  const std::vector<double> out = sampled(plan, {4.5, 0.0, 2.5, 1.5, 3.5, 100.0});
  const auto row = [&](std::size_t k, std::size_t f) { return out[k * kSampleFields + f]; };
  // 4.5 s: one second into the deceleration at 0.5 m/s^2 from 1 m/s at x = 2.
  CHECK(row(0, 0) == doctest::Approx(2.75));
  CHECK(row(0, 3) == doctest::Approx(0.5));
  CHECK(row(1, 0) == 1.0);
  CHECK(row(1, 3) == 0.0);
  // 2.5 s: one second into the acceleration from rest at x = 1.
  CHECK(row(2, 0) == doctest::Approx(1.25));
  CHECK(row(2, 1) == 1.0);
  CHECK(row(2, 2) == 0.0);
  CHECK(row(2, 3) == doctest::Approx(0.5));
  CHECK(row(3, 0) == 1.0);
  CHECK(row(4, 0) == doctest::Approx(2.0));
  CHECK(row(4, 3) == doctest::Approx(1.0));
  CHECK(row(5, 0) == 3.0);
  CHECK(row(5, 3) == 0.0);
}

TEST_CASE("sample: absent before the first state, a turn in place by the smaller angle") {
  // Starts at 1 s facing 350 degrees, turns to 10 degrees over [2, 4], an
  // instant turn to 90 at 4 s (the last state at that time counts).
  const Plan plan = one_agent({{1.0, 2, 2, 350, 0},
                               {2.0, 2, 2, 350, 0},
                               {4.0, 2, 2, 10, 0},
                               {4.0, 2, 2, 90, 0},
                               {5.0, 2, 2, 90, 0}});
  const std::vector<double> out = sampled(plan, {0.5, 3.0, 3.5, 4.0, NAN});
  CHECK(std::isnan(out[0]));
  CHECK(std::isnan(out[3]));
  CHECK(out[4 + 2] == doctest::Approx(0.0));
  CHECK(out[8 + 2] == doctest::Approx(5.0));
  CHECK(out[12 + 2] == 90.0);
  CHECK(out[12 + 0] == 2.0);
  CHECK(std::isnan(out[16]));
}

TEST_CASE("sample: several agents, a row per time and a column per agent") {
  Plan plan =
      one_agent({{0.0, 0, 0, 0, 0}, {0.0, 0, 0, 0, 1}, {2.0, 2, 0, 0, 1}, {2.0, 2, 0, 0, 0}});
  PlanAgent second;
  second.id = 1;
  second.goal = {0, 5};
  second.states = {{0.0, 0, 3, 90, 0}, {0.0, 0, 3, 90, 2}, {1.0, 0, 5, 90, 2}, {1.0, 0, 5, 90, 0}};
  plan.agents.push_back(second);
  const std::vector<double> out = sampled(plan, {0.5, 1.5});
  // t = 0.5: agent 0 at x 0.5 with 1 m/s; agent 1 at y 4 with 2 m/s.
  CHECK(out[0] == doctest::Approx(0.5));
  CHECK(out[3] == doctest::Approx(1.0));
  CHECK(out[4 + 1] == doctest::Approx(4.0));
  CHECK(out[4 + 2] == 90.0);
  CHECK(out[4 + 3] == doctest::Approx(2.0));
  // t = 1.5: agent 1 parked at its goal.
  CHECK(out[8] == doctest::Approx(1.5));
  CHECK(out[12 + 1] == 5.0);
  CHECK(out[12 + 3] == 0.0);
}

TEST_CASE("pose_between: a move follows constant acceleration, not a straight line in time") {
  // From rest to 2 m/s over 2 s: a = 1, s(τ) = τ²/2, so 0.5 m at τ = 1 (not 1 m).
  const State a{1.0, 1.0, 1.0, 0.0, 0.0};
  const State b{3.0, 3.0, 1.0, 0.0, 2.0};
  const Pose p = pose_between(a, b, 2.0);
  CHECK(p.x == doctest::Approx(1.5));
  CHECK(p.y == doctest::Approx(1.0));
  CHECK(p.v == doctest::Approx(1.0));
  CHECK(p.heading_deg == 0.0);
  // Braking: 2 -> 0 m/s over 2 m going south (+y): s(1) = 2·1 − 1/2 = 1.5.
  const Pose q = pose_between({0, 4, 0, 90, 2}, {2, 4, 2, 90, 0}, 1.0);
  CHECK(q.x == doctest::Approx(4.0));
  CHECK(q.y == doctest::Approx(1.5));
  CHECK(q.heading_deg == 90.0);
  CHECK(q.v == doctest::Approx(1.0));
}

TEST_CASE("pose_between: an inconsistent segment is stretched, its speed the rate drawn") {
  // Speeds say 1 m, positions say 2 m: scaled, continuous at both ends, and
  // the speed is that of the stretched motion (2 m/s), not the states' 1 m/s.
  const State a{0, 0, 0, 0, 1};
  const State b{1, 2, 0, 0, 1};
  CHECK(pose_between(a, b, 0.5).x == doctest::Approx(1.0));
  CHECK(pose_between(a, b, 1.0).x == doctest::Approx(2.0));
  CHECK(pose_between(a, b, 0.5).v == doctest::Approx(2.0));
  // Speeds that cover no distance: uniform along the segment.
  const Pose still_speeds = pose_between({0, 0, 0, 0, 0}, {2, 1, 0, 0, 0}, 0.5);
  CHECK(still_speeds.x == doctest::Approx(0.25));
  CHECK(still_speeds.v == doctest::Approx(0.5));
}

TEST_CASE("pose_between: a turn in place goes the shorter way round, at rest") {
  const Pose p = pose_between({0, 2, 1, 350, 0}, {1, 2, 1, 30, 0}, 0.25);
  CHECK(p.heading_deg == doctest::Approx(0.0).epsilon(1e-9));
  const Pose q = pose_between({0, 2, 1, 0, 0}, {2, 2, 1, 270, 0}, 1.0);
  CHECK(q.heading_deg == doctest::Approx(315.0));
  CHECK(q.x == 2.0);
  // A wait whose states claim a speed: the agent does not move, so 0.
  CHECK(pose_between({0, 2, 1, 0, 0.5}, {2, 2, 1, 0, 0.5}, 1.0).v == 0.0);
  CHECK(parked_at({3, 2, 1, 90, 1}).v == 0.0);
  CHECK(parked_at({3, 2, 1, 90, 1}).heading_deg == 90.0);
}

TEST_CASE("turn_angle_deg: the signed smaller angle, 180 counted positive") {
  CHECK(turn_angle_deg(350, 10) == 20.0);
  CHECK(turn_angle_deg(10, 350) == -20.0);
  CHECK(turn_angle_deg(0, 180) == 180.0);
  CHECK(turn_angle_deg(180, 0) == 180.0);
  CHECK(turn_angle_deg(90, 90 + 720) == 0.0);
  CHECK(turn_angle_deg(-90, 90) == 180.0);
}

TEST_CASE("sample: the rows are pose_between's on every segment, bit for bit") {
  const Plan plan = read_plan(std::string(MAPFKC_TEST_DATA) + "/validator/golden_plan.json");
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    const std::vector<State>& states = plan.agents[i].states;
    for (std::size_t k = 0; k + 1 < states.size(); ++k) {
      const State& a = states[k];
      const State& b = states[k + 1];
      if (!(b.t > a.t)) continue;
      std::vector<double> times;
      for (int j = 0; j < 16; ++j) times.push_back(a.t + (b.t - a.t) * j / 16.0);
      const std::vector<double> out = sampled(plan, times);
      for (std::size_t j = 0; j < times.size(); ++j) {
        const Pose p = pose_between(a, b, times[j]);
        const double* row = &out[(j * plan.agents.size() + i) * kSampleFields];
        INFO("agent " << i << " segment " << k << " t " << times[j]);
        CHECK(row[0] == p.x);
        CHECK(row[1] == p.y);
        CHECK(row[2] == p.heading_deg);
        CHECK(row[3] == p.v);
      }
    }
  }
}
