// Checks every executed plan a test produces: the independent validator
// must find no violation at its default tolerance, the agents keep their
// starts, goals and ids, and the stats agree with the states.
#pragma once

#include <doctest/doctest.h>

#include "mapfkc/execute/executor.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/validator/validator.hpp"

namespace mapfkc::test {

inline execute::ExecuteOptions robot(double radius, double v_max = 2.0, double a = 1.0,
                                     double d = 1.0, double turn = 1.0) {
  execute::ExecuteOptions o;
  o.model = Model{radius, v_max, a, d, turn};
  return o;
}

inline void check_executed(const Plan& source, const execute::ExecuteResult& result) {
  REQUIRE(result.complete);
  CHECK(result.deadlocks.empty());
  const Report report = validator::validate(result.plan);
  for (const Violation& v : report.violations) {
    MESSAGE(name_of(v.type) << " agents " << (v.agents.empty() ? -1 : v.agents[0]) << " t " << v.t
                            << " " << v.detail);
  }
  CHECK(report.violations.empty());
  REQUIRE(result.plan.agents.size() == source.agents.size());
  double sum = 0.0;
  double makespan = 0.0;
  for (std::size_t i = 0; i < source.agents.size(); ++i) {
    const PlanAgent& a = result.plan.agents[i];
    const PlanAgent& s = source.agents[i];
    CHECK(a.id == s.id);
    CHECK(a.goal == s.goal);
    CHECK(a.states.front().x == s.states.front().x);
    CHECK(a.states.front().y == s.states.front().y);
    CHECK(a.states.front().t == s.states.front().t);
    CHECK(a.states.back().v == 0.0);
    sum += a.states.back().t;
    makespan = std::max(makespan, a.states.back().t);
  }
  CHECK(result.stats.sum_of_costs == doctest::Approx(sum).epsilon(1e-12));
  CHECK(result.stats.makespan == doctest::Approx(makespan).epsilon(1e-12));
  CHECK(result.stats.states == result.plan.state_count());
}

}  // namespace mapfkc::test
