// Checks every plan a planner test produces: the independent validator
// must find no violation, and the plan must match its instance.
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/planner/planner.hpp"
#include "mapfkc/validator/validator.hpp"

namespace mapfkc::test {

/// The validator finds no violation but the goal unreached of each agent
/// without a path (and, where a start overlaps another agent's endpoint,
/// the collision that is then true of the file); every agent of the
/// instance is in the plan, in instance order, with its start and goal;
/// one without a path is one state at its start, listed in
/// planner.without_path; the stats agree with the states. For a
/// fixed-speed plan the validator is also told the model's real limits are
/// unlimited, as the plan says.
inline void check_plan(const Instance& instance, const planner::PlanResult& result) {
  const Report report = validator::validate(result.plan);
  std::set<int> unsolved(result.unsolved_ids.begin(), result.unsolved_ids.end());
  REQUIRE(result.outcomes.size() == instance.agents.size());
  std::set<int> overlapping;
  std::set<int> misfits;  // a start that does not fit: the parked disk meets the map
  for (const planner::AgentOutcome& o : result.outcomes) {
    CHECK((o.status == planner::AgentStatus::solved) == (unsolved.count(o.id) == 0));
    if (o.status == planner::AgentStatus::overlaps_endpoint) overlapping.insert(o.id);
    if (o.status == planner::AgentStatus::start_does_not_fit) misfits.insert(o.id);
  }
  std::set<int> goal_unreached;
  for (const Violation& v : report.violations) {
    const int agent = v.agents.empty() ? -1 : v.agents[0];
    if (v.type == ViolationType::goal && unsolved.count(agent) == 1) {
      goal_unreached.insert(agent);
      continue;
    }
    const bool explained = v.type == ViolationType::collision && v.t == 0.0 &&
                           std::any_of(v.agents.begin(), v.agents.end(),
                                       [&](int id) { return overlapping.count(id) == 1; });
    if (explained) continue;
    if ((v.type == ViolationType::obstacle || v.type == ViolationType::out_of_bounds) &&
        misfits.count(agent) == 1)
      continue;
    MESSAGE(name_of(v.type) << " agents " << agent << " t " << v.t << " " << v.detail);
    CHECK(false);
  }
  CHECK(goal_unreached == unsolved);
  CHECK(report.valid == unsolved.empty());
  Json without_path = Json::array();
  for (const planner::AgentOutcome& o : result.outcomes) {
    if (o.status != planner::AgentStatus::solved) without_path.push_back(o.id);
  }
  if (unsolved.empty()) {
    CHECK(result.plan.planner.find("without_path") == result.plan.planner.end());
  } else {
    CHECK(result.plan.planner.value("without_path", Json()) == without_path);
  }
  REQUIRE(result.plan.agents.size() == instance.agents.size());
  double sum = 0.0;
  double makespan = 0.0;
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const PlanAgent& a = result.plan.agents[i];
    const InstanceAgent& ia = instance.agents[i];
    REQUIRE(a.id == ia.id);
    REQUIRE(!a.states.empty());
    CHECK(a.states.front().x == ia.start.x);
    CHECK(a.states.front().y == ia.start.y);
    CHECK(a.states.front().t == 0.0);
    CHECK(a.states.front().heading_deg == ia.heading_deg);
    REQUIRE(a.start.has_value());
    CHECK(a.start->x == ia.start.x);
    CHECK(a.goal.x == ia.goal.x);
    CHECK(a.goal.y == ia.goal.y);
    if (unsolved.count(a.id) == 1) {
      CHECK(a.states.size() == 1);
      continue;
    }
    CHECK(a.states.back().x == ia.goal.x);
    CHECK(a.states.back().y == ia.goal.y);
    CHECK(a.states.back().v == 0.0);
    sum += a.states.back().t;
    makespan = std::max(makespan, a.states.back().t);
  }
  CHECK(result.stats.solved + unsolved.size() == result.plan.agents.size());
  CHECK(result.stats.agents == instance.agents.size());
  CHECK(result.stats.solved + result.unsolved_ids.size() == instance.agents.size());
  CHECK(result.stats.sum_of_costs == doctest::Approx(sum).epsilon(1e-9));
  CHECK(result.stats.makespan == doctest::Approx(makespan).epsilon(1e-9));
}

}  // namespace mapfkc::test
