// The digest that ties a report to its plan (plan_digest.hpp) and the
// refusal of a report of another plan (issue 24, item 5).
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "mapfkc/format/plan_digest.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using mapfkc::test::expect_input_error;

namespace {

Plan two_agent_plan() {
  Plan plan;
  plan.model = Model{0.5, 2.0, 1.0, 1.0, 1.0};
  PlanAgent a;
  a.id = 0;
  a.goal = {3, 1};
  a.states = {{0, 1, 1, 0, 0}, {2, 3, 1, 0, 0}};
  PlanAgent b;
  b.id = 7;
  b.goal = {1, 3};
  b.states = {{0, 1, 3, 0, 0}};
  plan.agents = {a, b};
  return plan;
}

Report report_of(const Plan& plan) {
  Report r;
  r.limits = {0.5, 2.0, 1.0, 1.0, 1.0, 1e-6};
  r.agents = plan.agents.size();
  r.states = plan.state_count();
  r.plan_digest = plan_digest(plan);
  return r;
}

}  // namespace

TEST_CASE("plan digest: FNV-1a 64 over ids, goals and states, as docs/formats.md defines it") {
  const Plan plan = two_agent_plan();
  const std::string digest = plan_digest(plan);
  CHECK(is_plan_digest(digest));
  CHECK(digest.starts_with("fnv1a64:"));
  CHECK(plan_digest(two_agent_plan()) == digest);
  // The empty plan is FNV-1a's offset basis: nothing was hashed.
  CHECK(plan_digest(Plan{}) == "fnv1a64:cbf29ce484222325");
  // One agent, id 0, goal (0, 0), no states: 32 zero bytes hashed.
  Plan zero;
  zero.agents.push_back(PlanAgent{});
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (int i = 0; i < 32; ++i) h = (h ^ 0U) * 0x100000001b3ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  CHECK(plan_digest(zero) == std::string("fnv1a64:") + hex);

  Plan moved = two_agent_plan();
  moved.agents[0].states[1].x = 3.0000001;
  CHECK(plan_digest(moved) != digest);
  Plan renamed = two_agent_plan();
  renamed.agents[1].id = 8;
  CHECK(plan_digest(renamed) != digest);
  Plan signed_zero = two_agent_plan();
  signed_zero.agents[0].states[0].heading_deg = -0.0;
  CHECK(plan_digest(signed_zero) == digest);
  Plan remodelled = two_agent_plan();  // the limits are the report's own
  remodelled.model.v_max = 1.0;
  CHECK(plan_digest(remodelled) == digest);
}

TEST_CASE("plan digest: a report of another plan is refused, naming both files") {
  const Plan plan = two_agent_plan();
  CHECK_NOTHROW(check_report_of_plan(report_of(plan), "r.json", plan, "p.json"));

  Plan bigger = two_agent_plan();
  bigger.agents[1].states.push_back({5, 1, 3, 0, 0});
  expect_input_error([&] { check_report_of_plan(report_of(bigger), "r.json", plan, "p.json"); },
                     "r.json: /summary: a report of another plan than p.json: 2 agents, 4 states "
                     "against the plan's 2 agents, 3 states");

  Plan moved = two_agent_plan();
  moved.agents[0].states[1].x = 2.5;
  expect_input_error([&] { check_report_of_plan(report_of(moved), "r.json", plan, "p.json"); },
                     "r.json: /summary/plan_digest: a report of another plan than p.json: digest "
                     "fnv1a64:");
}

TEST_CASE("plan digest: an older report without a digest is matched by its counts") {
  const Plan plan = two_agent_plan();
  Report old = report_of(plan);
  old.plan_digest.reset();
  CHECK_NOTHROW(check_report_of_plan(old, "r.json", plan, "p.json"));
  old.states = 602;
  expect_input_error([&] { check_report_of_plan(old, "r.json", plan, "p.json"); },
                     "602 states against the plan's 2 agents, 3 states");
}

TEST_CASE("plan digest: a violation of an agent the plan does not have is refused") {
  const Plan plan = two_agent_plan();
  Report r = report_of(plan);
  Violation v;
  v.type = ViolationType::collision;
  v.agents = {0, 999};
  r.violations = {v};
  r.valid = false;
  expect_input_error([&] { check_report_of_plan(r, "r.json", plan, "p.json"); },
                     "r.json: /violations/0/agents/1: agent 999 is not in p.json");
  r.violations[0].type = ViolationType::speed;
  r.violations[0].agents = {7};
  CHECK_NOTHROW(check_report_of_plan(r, "r.json", plan, "p.json"));
}

TEST_CASE("plan digest: written in the summary, read back, a malformed one refused") {
  const Plan plan = two_agent_plan();
  const std::string text = format_report(report_of(plan));
  CHECK(text.find("\"summary\": {\"agents\": 2, \"states\": 3, \"plan_digest\": \"fnv1a64:") !=
        std::string::npos);
  CHECK(parse_report(text, "r.json").plan_digest == plan_digest(plan));
  std::string bad = text;
  bad.replace(bad.find("fnv1a64:"), 8, "sha1:xx:");
  expect_input_error([&] { parse_report(bad, "r.json"); },
                     "r.json: /summary/plan_digest: expected \"fnv1a64:\" and 16 lowercase hex");
}
