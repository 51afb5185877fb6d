// The renderer's sampler (render/src/motion_sampler.hpp): absent and parked
// agents, the moving index, trails, and that it draws the validator's motion
// (validator/sample.hpp) exactly.
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "mapfkc/format/plan.hpp"
#include "mapfkc/validator/sample.hpp"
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

TEST_CASE("agents are absent before their first state and parked after the last") {
  const Plan plan = plan_with({{{2, 1, 1, 0, 0}, {3, 1.5, 1, 0, 1}, {4, 2, 1, 0, 0}}});
  MotionSampler sampler(plan);
  CHECK_FALSE(sampler.sample(1.9)[0].present);
  CHECK(sampler.sample(2.0)[0].x == 1.0);
  CHECK(sampler.sample(100.0)[0].x == 2.0);
  CHECK(sampler.sample(100.0)[0].v == 0.0);
}

TEST_CASE("a parked agent is at rest even where its last state gives a speed") {
  const Plan plan = plan_with({{{0, 1, 1, 0, 0}, {2, 3, 1, 0, 2}}});
  MotionSampler sampler(plan);
  CHECK(sampler.sample(2.0)[0].x == 3.0);
  CHECK(sampler.sample(2.0)[0].v == 0.0);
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

namespace {

/// Every field of the sampler's poses against validator::sample_plan at
/// `times`, compared with ==: the same law, the same arithmetic.
void check_same_as_sample_plan(const Plan& plan, const std::vector<double>& times) {
  const std::size_t agents = plan.agents.size();
  std::vector<double> sampled(times.size() * agents * validator::kSampleFields);
  validator::sample_plan(plan, times, sampled);
  MotionSampler sampler(plan);
  std::size_t compared = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::vector<AgentPose>& poses = sampler.sample(times[k]);
    for (std::size_t i = 0; i < agents; ++i) {
      const double* want = &sampled[(k * agents + i) * validator::kSampleFields];
      const AgentPose& got = poses[i];
      INFO("agent " << i << " at t = " << times[k]);
      REQUIRE(got.present == !std::isnan(want[0]));
      if (!got.present) continue;
      CHECK(got.x == want[0]);
      CHECK(got.y == want[1]);
      CHECK(got.heading_deg == want[2]);
      CHECK(got.v == want[3]);
      ++compared;
    }
  }
  CHECK(2 * compared > times.size() * agents);  // most agents present most of the time
}

/// Times over the plan's span and a little past it, irregular so that they
/// fall inside pieces, plus every state's own time and its neighbours.
std::vector<double> times_over(const Plan& plan, int count) {
  const double start = plan_start_s(plan);
  const double end = plan_end_s(plan);
  std::vector<double> times;
  for (int i = 0; i <= count; ++i) {
    const double u = (i + 0.5 * std::sin(i * 1.7)) / count;
    times.push_back(start - 0.5 + (end - start + 1.0) * u);
  }
  for (const PlanAgent& agent : plan.agents) {
    for (const State& s : agent.states) {
      times.push_back(s.t);
      times.push_back(std::nextafter(s.t, -HUGE_VAL));
      times.push_back(std::nextafter(s.t, HUGE_VAL));
    }
  }
  return times;
}

}  // namespace

TEST_CASE("the sampler draws the validator's motion exactly, on real plans") {
  for (const std::string file : {"render/small_plan.json", "review/head_on_plan.json",
                                 "validator/golden_plan.json", "validator/spec_example.json"}) {
    INFO(file);
    const Plan plan = read_plan(test::data(file).string());
    check_same_as_sample_plan(plan, times_over(plan, 2000));
  }
  for (const std::string file : {"plan/demo_h2_step0.5.plan.json", "plan/demo_fixed1.plan.json"}) {
    INFO(file);
    // The golden plans name their map as the demo instance does, beside samples/.
    std::ifstream in(std::filesystem::path(MAPFKC_GOLDEN) / file, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    const Plan plan = parse_plan(text, test::samples("golden.plan.json"));
    check_same_as_sample_plan(plan, times_over(plan, 1500));
  }
}

TEST_CASE("the sampler draws the validator's motion exactly on turns and inconsistent segments") {
  // Agent 0: a turn in place over 2 s the short way round (350 -> 10), an
  // instant turn, then a move whose length (3 m) its speeds (1 m) disagree
  // with, so that it is stretched; agent 1: a wait with speeds that are not
  // 0, a speed jump, a move with a negative speed, and a last state moving.
  const Plan plan = plan_with(
      {{{0, 1, 1, 350, 0}, {2, 1, 1, 10, 0}, {2, 1, 1, 0, 0}, {3, 4, 1, 0, 2}, {4, 5, 1, 0, 0}},
       {{0.5, 8, 2, 180, 0.5},
        {1.5, 8, 2, 180, 0.5},
        {1.5, 8, 2, 180, 1},
        {3, 6, 2, 180, -0.5},
        {4, 5.5, 2, 180, 1}}});
  check_same_as_sample_plan(plan, times_over(plan, 500));
  MotionSampler sampler(plan);
  // The stretched move: speed is the rate at which the drawn disk moves
  // (3 m where the speeds say 1 m: three times faster), not the states' speed.
  CHECK(sampler.sample(3.0 - 1e-9)[0].v == doctest::Approx(6.0));
  CHECK(sampler.sample(1.0)[0].heading_deg == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(sampler.sample(1.0)[1].v == 0.0);  // in place: at rest, whatever the states say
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
