// --repair: the agents a deadlock leaves standing are brought home one at a
// time; every agent arrives, those whose paths changed are listed with the
// cell and time where the new path begins, and the plan validates.
#include <doctest/doctest.h>

#include <string>

#include "execute_checks.hpp"
#include "mapfkc/import/importer.hpp"

using namespace mapfkc;
using namespace mapfkc::test;

namespace {

Plan lacam(const std::string& name) {
  ImportOptions options;
  options.map = std::string(MAPFKC_TEST_DATA) + "/execute/open4.map";
  return find_importer("lacam").read(std::string(MAPFKC_TEST_DATA) + "/execute/" + name, options);
}

std::vector<int> repaired_ids(const execute::ExecuteResult& r) {
  std::vector<int> ids;
  for (const execute::Repaired& x : r.repaired) ids.push_back(x.agent_id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

TEST_CASE("execute --repair: rotations and swaps drive to the end and validate") {
  const struct {
    const char* file;
    std::vector<int> cycle;  // the deadlock's agents
    std::vector<int> moved;  // the agents whose paths change
  } cases[] = {
      {"rotation.txt", {0, 1, 2, 3}, {0, 1, 2, 3}},
      {"rotation4.txt", {0, 1, 2, 3}, {0, 1, 2, 3}},
      {"swap.txt", {0, 1}, {0, 1}},
      {"swap_blocked.txt", {0, 1}, {0, 1, 2}},
  };
  for (const auto& c : cases) {
    for (double radius : {0.3, 0.5}) {
      CAPTURE(c.file);
      CAPTURE(radius);
      const Plan source = lacam(c.file);
      execute::ExecuteOptions o = robot(radius);
      const execute::ExecuteResult before = execute::execute_plan(source, o);
      CHECK_FALSE(before.complete);
      REQUIRE_FALSE(before.deadlocks.empty());
      CHECK(before.deadlocks[0].agent_ids == c.cycle);
      o.repair = true;
      const execute::ExecuteResult r = execute::execute_plan(source, o);
      check_executed(source, r);
      CHECK(r.stats.stuck_ids.empty());
      CHECK(r.deadlocks.size() == before.deadlocks.size());  // still reported
      CHECK(repaired_ids(r) == c.moved);
      for (const execute::Repaired& x : r.repaired) {
        // The new path begins where the agent stood once the others had parked.
        const PlanAgent& a = r.plan.agents[static_cast<std::size_t>(x.agent_id)];
        const auto it = std::find_if(a.states.begin(), a.states.end(),
                                     [&](const State& s) { return s.t >= x.t; });
        REQUIRE(it != a.states.end());
        CHECK(it->x == x.cell.x);
        CHECK(it->y == x.cell.y);
        CHECK(x.t >= before.stats.makespan);
      }
    }
  }
}

TEST_CASE("execute --repair: three agents round a block with a free cell follow, no repair") {
  // lacam writes this as a rotation; with the fourth cell free it is a
  // chain of followers, not a cycle (cycles of 4-neighbours are even), so
  // it drives as it is and --repair changes nothing.
  const Plan source = lacam("rotation3.txt");
  for (double radius : {0.3, 0.5}) {
    execute::ExecuteOptions o = robot(radius);
    const std::string plain = format_plan(execute::execute_plan(source, o).plan, "out.json");
    o.repair = true;
    const execute::ExecuteResult r = execute::execute_plan(source, o);
    check_executed(source, r);
    CHECK(r.repaired.empty());
    CHECK(format_plan(r.plan, "out.json") == plain);
  }
}

TEST_CASE("execute --repair: an agent with no way home is named") {
  // A swap in a corridor one cell wide: neither can step aside.
  Plan swap = lacam("swap.txt");
  swap.map.grid = Grid({"..", "@@"});
  execute::ExecuteOptions o = robot(0.5);
  o.repair = true;
  const execute::ExecuteResult r = execute::execute_plan(swap, o);
  CHECK_FALSE(r.complete);
  CHECK(r.stats.stuck_ids == std::vector<int>{0, 1});
  CHECK(r.repaired_unreachable == std::vector<int>{0, 1});
  CHECK(r.plan.agents.empty());
}
