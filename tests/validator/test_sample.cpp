#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "mapfkc/format/motion.hpp"
#include "mapfkc/format/plan.hpp"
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
