#include <cmath>

#include "mapfkc/format/plan.hpp"
#include "motion_sampler.hpp"
#include "synthetic_plan.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::render;

namespace {

Plan plan_with(std::vector<std::vector<State>> agents) {
  Plan plan;
  plan.map.grid = Grid({"..........", "..........", ".........."});
  for (std::size_t i = 0; i < agents.size(); ++i) {
    PlanAgent agent;
    agent.id = static_cast<int>(i);
    agent.states = std::move(agents[i]);
    agent.goal = {agent.states.back().x, agent.states.back().y};
    plan.agents.push_back(std::move(agent));
  }
  return plan;
}

}  // namespace

TEST_CASE("a move follows constant acceleration, not a straight line in time") {
  // From rest to 2 m/s over 2 s: a = 1, s(τ) = τ²/2, so 0.5 m at τ = 1 (not 1 m).
  const State a{1.0, 1.0, 1.0, 0.0, 0.0};
  const State b{3.0, 3.0, 1.0, 0.0, 2.0};
  const AgentPose p = pose_between(a, b, 2.0);
  CHECK(p.present);
  CHECK(p.x == doctest::Approx(1.5));
  CHECK(p.y == doctest::Approx(1.0));
  CHECK(p.v == doctest::Approx(1.0));
  CHECK(p.heading_deg == 0.0);
  // Braking: 2 -> 0 m/s over 2 m going south (+y): s(1) = 2·1 − 1/2 = 1.5.
  const AgentPose q = pose_between({0, 4, 0, 90, 2}, {2, 4, 2, 90, 0}, 1.0);
  CHECK(q.x == doctest::Approx(4.0));
  CHECK(q.y == doctest::Approx(1.5));
  CHECK(q.heading_deg == 90.0);
}

TEST_CASE("an inconsistent segment still ends at its end state") {
  // Speeds say 1 m, positions say 2 m: scaled, continuous at both ends.
  const State a{0, 0, 0, 0, 1};
  const State b{1, 2, 0, 0, 1};
  CHECK(pose_between(a, b, 0.5).x == doctest::Approx(1.0));
  CHECK(pose_between(a, b, 1.0).x == doctest::Approx(2.0));
}

TEST_CASE("a turn in place goes the shorter way round") {
  const AgentPose p = pose_between({0, 2, 1, 350, 0}, {1, 2, 1, 30, 0}, 0.25);
  CHECK(p.heading_deg == doctest::Approx(0.0).epsilon(1e-9));
  const AgentPose q = pose_between({0, 2, 1, 0, 0}, {2, 2, 1, 270, 0}, 1.0);
  CHECK(q.heading_deg == doctest::Approx(315.0));
  CHECK(q.x == 2.0);
}

TEST_CASE("agents are absent before their first state and parked after the last") {
  const Plan plan = plan_with({{{2, 1, 1, 0, 0}, {3, 1.5, 1, 0, 1}, {4, 2, 1, 0, 0}}});
  MotionSampler sampler(plan);
  CHECK_FALSE(sampler.sample(1.9)[0].present);
  CHECK(sampler.sample(2.0)[0].x == 1.0);
  CHECK(sampler.sample(100.0)[0].x == 2.0);
  CHECK(sampler.sample(100.0)[0].v == 0.0);
}

TEST_CASE("a speed jump takes effect at its time") {
  // A classical start: 0 -> 1 m/s at t = 0, 1 m/s to x = 4 at t = 3, stop.
  const Plan plan =
      plan_with({{{0, 1, 1, 0, 0}, {0, 1, 1, 0, 1}, {3, 4, 1, 0, 1}, {3, 4, 1, 0, 0}}});
  MotionSampler sampler(plan);
  CHECK(sampler.sample(0.0)[0].v == 1.0);
  CHECK(sampler.sample(1.5)[0].x == doctest::Approx(2.5));
  CHECK(sampler.sample(3.0)[0].v == 0.0);
}

TEST_CASE("the moving index gives the same poses in any order of times") {
  const Plan plan = test::aisle_plan(map_ref_from_file(test::samples("maps/map1.map")), 30, 30.0);
  REQUIRE(plan.agents.size() == 30);
  MotionSampler forward(plan);
  MotionSampler jumping(plan);
  for (int i = 0; i <= 300; ++i) {
    const double t = i * 0.1;
    const double back = std::fmod(i * 7.3, 30.0);  // out of order
    const std::vector<AgentPose> a = forward.sample(t);
    jumping.sample(back);
    const std::vector<AgentPose> b = jumping.sample(t);
    for (std::size_t k = 0; k < a.size(); ++k) {
      CHECK(a[k].x == b[k].x);
      CHECK(a[k].y == b[k].y);
      CHECK(a[k].v == b[k].v);
      CHECK(a[k].heading_deg == b[k].heading_deg);
    }
  }
}

TEST_CASE("a trail follows the path over its window, ending at the agent") {
  const Plan plan = plan_with({{{0, 0, 1, 0, 0},
                                {2, 2, 1, 0, 2},
                                {3, 3.5, 1, 0, 1},
                                {4, 4, 1, 0, 0},
                                {5, 4, 1, 90, 0},
                                {6, 4, 1.5, 90, 1},
                                {7, 4, 2, 90, 0}}});
  MotionSampler sampler(plan);
  std::vector<TrailPoint> trail;
  sampler.sample(6.0);
  sampler.trail(0, 2.5, trail);
  // From the pose at 2.5 through the states at 3, 4, 5 to the agent at 6.
  REQUIRE(trail.size() == 5);
  CHECK(trail.front().t == 2.5);
  CHECK(trail.front().x == doctest::Approx(2.875));  // 2 + 2·0.5 − 0.5²/2
  CHECK(trail[1].x == 3.5);
  CHECK(trail.back().x == 4.0);
  CHECK(trail.back().y == doctest::Approx(1.5));
  sampler.sample(0.5);
  sampler.trail(0, -1.0, trail);
  REQUIRE(trail.size() == 2);  // the start state, then the agent
  CHECK(trail.front().t == 0.0);
}

TEST_CASE("a plan's time span") {
  const Plan plan =
      plan_with({{{1, 0, 0, 0, 0}, {5, 0, 0, 0, 0}}, {{0.5, 1, 0, 0, 0}, {3, 1, 0, 0, 0}}});
  CHECK(plan_start_s(plan) == 0.5);
  CHECK(plan_end_s(plan) == 5.0);
  CHECK(plan_end_s(Plan{}) == 0.0);
}
