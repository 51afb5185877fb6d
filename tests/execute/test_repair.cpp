// --repair: the agents a deadlock leaves standing are brought home one at a
// time; every agent arrives, those whose paths changed are listed with the
// cell and time where the new path begins, and the plan validates.
#include <doctest/doctest.h>

#include <string>

#include "execute_checks.hpp"
#include "mapfkc/base/random.hpp"
#include "mapfkc/import/importer.hpp"

using namespace mapfkc;
using namespace mapfkc::test;

namespace {

Plan lacam(const std::string& name, const std::string& map = "open4.map") {
  import::ImportOptions options;
  options.map = std::string(MAPFKC_TEST_DATA) + "/execute/" + map;
  return import::find_importer("lacam").read(std::string(MAPFKC_TEST_DATA) + "/execute/" + name,
                                             options);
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

TEST_CASE(
    "execute --repair: lacam3's own rotation, in both passing orders, with and without delays") {
  const Plan source = lacam("lacam3_open8.txt", "open8.map");
  for (execute::Passing passing : {execute::Passing::fixed, execute::Passing::switched}) {
    for (double p : {0.0, 0.3}) {
      CAPTURE(p);
      execute::ExecuteOptions o = robot(0.5);
      o.passing = passing;
      o.delays = {p, 2.0, 4};
      const execute::ExecuteResult before = execute::execute_plan(source, o);
      CHECK_FALSE(before.complete);
      REQUIRE(before.deadlocks.size() == 1);
      CHECK(before.deadlocks[0].agent_ids == std::vector<int>{9, 10, 11, 19});
      o.repair = true;
      const execute::ExecuteResult r = execute::execute_plan(source, o);
      check_executed(source, r);
      CHECK(r.stats.stuck_ids.empty());
      CHECK(r.stats.passing == execute::Passing::fixed);  // a deadlocked source keeps its order
      CHECK(repaired_ids(r) == std::vector<int>{9, 10, 11, 14, 19});
      // Planned together: all five set off at once, once the others have parked.
      for (const execute::Repaired& x : r.repaired) CHECK(x.t == r.repaired.front().t);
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

TEST_CASE(
    "execute --repair: random rotations and swaps on cluttered maps, with and without delays") {
  // 2 x 2 blocks on a 24 x 24 map with random obstacles; in each block four
  // agents go round in one step or two swap. Every executed plan validates; an agent the repair
  // cannot bring home is named, and the partial plan then misses exactly those goals.
  std::size_t complete = 0, runs = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SplitMix64 rng(seed);
    std::vector<std::string> rows(24, std::string(24, '.'));
    for (auto& row : rows) {
      for (char& c : row) {
        if (rng.next() % 100 < 12) c = '@';
      }
    }
    std::vector<std::vector<Cell>> paths;
    std::vector<bool> used(24 * 24, false);
    auto free_block = [&](int x, int y) {
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx)
          if (rows[static_cast<std::size_t>(y + dy)][static_cast<std::size_t>(x + dx)] != '.' ||
              used[static_cast<std::size_t>((y + dy) * 24 + x + dx)])
            return false;
      return true;
    };
    for (int by = 1; by + 2 < 24; by += 4) {
      for (int bx = 1; bx + 2 < 24; bx += 4) {
        if (!free_block(bx, by) || rng.next() % 3 == 0) continue;
        const Cell ring[4] = {{bx, by}, {bx + 1, by}, {bx + 1, by + 1}, {bx, by + 1}};
        const bool swap = rng.next() % 3 == 0;
        for (int i = 0; i < (swap ? 2 : 4); ++i) {
          const Cell to = swap ? ring[1 - i] : ring[(i + 1) % 4];
          paths.push_back({ring[i], to});
          used[static_cast<std::size_t>(ring[i].y * 24 + ring[i].x)] = true;
        }
      }
    }
    const Plan plan = grid_plan(rows, paths);
    for (double radius : {0.3, 0.5}) {
      for (double p : {0.0, 0.4}) {
        CAPTURE(seed);
        CAPTURE(radius);
        CAPTURE(p);
        execute::ExecuteOptions o = robot(radius);
        o.delays = {p, 2.0, seed};
        o.repair = true;
        o.partial = true;
        const execute::ExecuteResult r = execute::execute_plan(plan, o);
        ++runs;
        if (r.complete) {
          ++complete;
          check_executed(plan, r);
          continue;
        }
        CHECK(r.stats.stuck_ids == r.repaired_unreachable);
        const Report report = validator::validate(r.plan);
        std::size_t goals = 0;
        for (const Violation& v : report.violations) {
          CHECK(v.type == ViolationType::goal);
          goals += v.type == ViolationType::goal;
        }
        CHECK(goals == r.stats.stuck_ids.size() - r.stats.stuck_at_goal_ids.size());
        check_pieces(r.plan);
      }
    }
  }
  MESSAGE(complete << " of " << runs << " repaired runs bring every agent home");
  CHECK(complete * 4 >= runs * 3);  // the clutter walls in only a few
}

TEST_CASE("an executed plan carries its costs, holds, repairs and deadlocks for its page") {
  const Plan source = lacam("rotation.txt");
  execute::ExecuteOptions o = robot(0.3);
  o.repair = true;
  const execute::ExecuteResult r = execute::execute_plan(source, o);
  REQUIRE(r.plan.planner.contains("execution"));
  const Json& e = r.plan.planner["execution"];
  CHECK(e["sum_of_costs"].get<double>() == r.stats.sum_of_costs);
  CHECK(e["source_sum_of_costs"].get<double>() == r.stats.source_sum_of_costs);
  CHECK(e["stretch"].get<double>() == r.stats.stretch);
  CHECK(e["holds"].get<std::size_t>() == r.stats.holds);
  REQUIRE(e["repaired"].size() == r.repaired.size());
  for (std::size_t k = 0; k < r.repaired.size(); ++k) {
    CHECK(e["repaired"][k]["agent"].get<int>() == r.repaired[k].agent_id);
    CHECK(e["repaired"][k]["cell"] == Json::array({r.repaired[k].cell.x, r.repaired[k].cell.y}));
    CHECK(e["repaired"][k]["t"].get<double>() == r.repaired[k].t);
  }
  REQUIRE(e["deadlocks"].size() == r.deadlocks.size());
  CHECK(e["deadlocks"][0]["agents"] == Json(r.deadlocks[0].agent_ids));
  CHECK(e["deadlocks"][0]["cells"].size() == r.deadlocks[0].cells.size());
  // The written file keeps it: the page reads nothing else.
  const Plan back = parse_plan(format_plan(r.plan, "out.json"), "out.json");
  CHECK(back.planner["execution"] == e);
}
