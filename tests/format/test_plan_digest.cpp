// The digest that ties a report to its plan (plan_digest.hpp) and the
// refusal of a report of another plan.
#include <doctest/doctest.h>

#include <bit>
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

/// FNV-1a 64 over 8-byte little-endian words, written out as the test's own
/// copy of formats.md's definition.
class Fnv1a64Bytes {
 public:
  void add(std::uint64_t word) {
    for (int byte = 0; byte < 8; ++byte)
      hash_ = (hash_ ^ ((word >> (8 * byte)) & 0xffU)) * 0x100000001b3ULL;
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

Report report_of(const Plan& plan) {
  Report r;
  r.limits = {0.5, 2.0, 1.0, 1.0, 1.0, 1e-6};
  r.agents = plan.agents.size();
  r.states = plan.state_count();
  r.plan_digest = plan_digest(plan);
  return r;
}

}  // namespace

TEST_CASE(
    "plan digest: FNV-1a 64 over the map, the models, and each agent, as formats.md defines it") {
  const Plan plan = two_agent_plan();
  const std::string digest = plan_digest(plan);
  CHECK(is_plan_digest(digest));
  CHECK(digest.starts_with("fnv1a64v2:"));
  CHECK(plan_digest(two_agent_plan()) == digest);
  // The empty plan: a 0x0 map (two zero words), the default model, no agents.
  Fnv1a64Bytes h;
  h.add(0);
  h.add(0);
  for (double limit : {0.5, 2.0}) h.add(std::bit_cast<std::uint64_t>(limit));
  for (double limit : {1.0, 1.0}) {
    h.add(1);
    h.add(std::bit_cast<std::uint64_t>(limit));
  }
  h.add(std::bit_cast<std::uint64_t>(1.0));
  h.add(0);
  CHECK(plan_digest(Plan{}) == "fnv1a64v2:" + h.hex());

  Plan moved = two_agent_plan();
  moved.agents[0].states[1].x = 3.0000001;
  CHECK(plan_digest(moved) != digest);
  Plan renamed = two_agent_plan();
  renamed.agents[1].id = 8;
  CHECK(plan_digest(renamed) != digest);
  Plan signed_zero = two_agent_plan();
  signed_zero.agents[0].states[0].heading_deg = -0.0;
  CHECK(plan_digest(signed_zero) == digest);
}

TEST_CASE("plan digest: whatever the validator reads changes it") {
  const Plan plan = two_agent_plan();
  const std::string digest = plan_digest(plan);
  Plan remodelled = two_agent_plan();
  remodelled.model.v_max = 1.0;
  CHECK(plan_digest(remodelled) != digest);
  Plan unlimited = two_agent_plan();
  unlimited.model.a_max.reset();
  CHECK(plan_digest(unlimited) != digest);
  Plan own_model = two_agent_plan();
  own_model.agents[1].model = Model{0.9, 2.0, 1.0, 1.0, 1.0};
  CHECK(plan_digest(own_model) != digest);
  Plan same_own_model = two_agent_plan();  // an own model equal to the plan's is still said
  same_own_model.agents[1].model = same_own_model.model;
  CHECK(plan_digest(same_own_model) != digest);
  Plan started = two_agent_plan();
  started.agents[0].start = Point{1, 1};
  CHECK(plan_digest(started) != digest);
  Plan elsewhere = started;
  elsewhere.agents[0].start = Point{1, 2};
  CHECK(plan_digest(elsewhere) != plan_digest(started));

  Plan mapped = two_agent_plan();
  mapped.map.grid = Grid({"....", "....", "....", "...."});
  const std::string on_open_map = plan_digest(mapped);
  CHECK(on_open_map != digest);
  Plan shelf = mapped;
  shelf.map.grid = Grid({"....", "..@.", "....", "...."});
  CHECK(plan_digest(shelf) != on_open_map);
  Plan tree = mapped;  // '@' and 'T' block alike: the verdict cannot differ
  tree.map.grid = Grid({"....", "..T.", "....", "...."});
  CHECK(plan_digest(tree) == plan_digest(shelf));
  Plan wider = mapped;
  wider.map.grid = Grid({".....", ".....", ".....", "....."});
  CHECK(plan_digest(wider) != on_open_map);
  Plan transposed = mapped;  // 2x8 has the 16 cells of 4x4
  transposed.map.grid = Grid({"........", "........"});
  CHECK(plan_digest(transposed) != on_open_map);
  Plan file_map = mapped;  // where the map came from is not part of it
  file_map.map.file = "/elsewhere/open.map";
  CHECK(plan_digest(file_map) == on_open_map);
  Plan metadata = two_agent_plan();
  metadata.planner = Json{{"name", "other"}};
  CHECK(plan_digest(metadata) == digest);
}

TEST_CASE("plan digest: numbers spelled differently are the same plan") {
  const std::string a =
      R"({"format": "mapfkc.plan", "version": 1, "map": {"width": 3, "height": 1, "rows": ["..."]},
          "model": {"radius": 0.5, "v_max": 2, "a_max": 1, "d_max": 1, "turn_time": 1},
          "agents": [{"id": 0, "goal": [2, 0], "states": [[0, 0, 0, 0, 0], [3, 2, 0, 0, 0]]}]})";
  const auto spelled = [](std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
  };
  const std::string b = spelled(spelled(a, "\"v_max\": 2", "\"v_max\": 2.0"), "[3, 2, 0, 0, 0]",
                                "[3e0, 2.00, 0, 0.0, -0]");
  CHECK(plan_digest(parse_plan(a, "a.json")) == plan_digest(parse_plan(b, "b.json")));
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
                     "fnv1a64v2:");
}

TEST_CASE("plan digest: a report without a digest is matched by its counts, and says so") {
  const Plan plan = two_agent_plan();
  CHECK(check_report_of_plan(report_of(plan), "r.json", plan, "p.json") == ReportMatch::digest);
  Report old = report_of(plan);
  old.plan_digest.reset();
  CHECK(check_report_of_plan(old, "r.json", plan, "p.json") == ReportMatch::counts_only);
  old.states = 602;
  expect_input_error([&] { check_report_of_plan(old, "r.json", plan, "p.json"); },
                     "602 states against the plan's 2 agents, 3 states");
}

TEST_CASE("plan digest: a report of the older rule is refused, naming the rule") {
  const Plan plan = two_agent_plan();
  Report old = report_of(plan);
  old.plan_digest = "fnv1a64:5d1e0c2b7a9f3e41";
  CHECK(is_older_plan_digest(*old.plan_digest));
  CHECK_FALSE(is_plan_digest(*old.plan_digest));
  expect_input_error([&] { check_report_of_plan(old, "r.json", plan, "p.json"); },
                     "r.json: /summary/plan_digest: digest fnv1a64:5d1e0c2b7a9f3e41 is of the "
                     "older rule (\"fnv1a64:\": the states only, not the map and models), so it "
                     "cannot tell this plan from another; validate p.json again for a "
                     "\"fnv1a64v2:\" digest");
  // Read, it is kept as it is, so that the refusal can name it.
  std::string text = format_report(report_of(plan));
  text.replace(text.find("fnv1a64v2:"), 26, "fnv1a64:5d1e0c2b7a9f3e41");
  CHECK(parse_report(text, "r.json").plan_digest == "fnv1a64:5d1e0c2b7a9f3e41");
}

TEST_CASE("plan digest: the report of a plan on another map or with another model is refused") {
  Plan plan = two_agent_plan();
  plan.map.grid = Grid({"....", "....", "....", "...."});
  const Report report = report_of(plan);
  Plan shelf = plan;
  shelf.map.grid = Grid({"....", ".@..", "....", "...."});
  expect_input_error([&] { check_report_of_plan(report, "r.json", shelf, "p.json"); },
                     "(same counts; the map, a model, a start or the states differ)");
  Plan wide = plan;
  wide.agents[1].model = Model{0.9, 2.0, 1.0, 1.0, 1.0};
  expect_input_error([&] { check_report_of_plan(report, "r.json", wide, "p.json"); },
                     "r.json: /summary/plan_digest: a report of another plan than p.json");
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
  CHECK(text.find("\"summary\": {\"agents\": 2, \"states\": 3, \"plan_digest\": \"fnv1a64v2:") !=
        std::string::npos);
  CHECK(parse_report(text, "r.json").plan_digest == plan_digest(plan));
  std::string bad = text;
  bad.replace(bad.find("fnv1a64v2:"), 10, "sha1:xxxx:");
  expect_input_error([&] { parse_report(bad, "r.json"); },
                     "r.json: /summary/plan_digest: expected \"fnv1a64v2:\" and 16 lowercase hex");
}
