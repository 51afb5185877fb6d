// Every importer's samples (tests/data/import, and tests/data/execute for a
// complete libMultiRobotPlanning schedule) driven by a real robot: a grid
// plan executes and validates, a swap is a deadlock, a plan that is not on
// the grid's centres (any-angle planners) is refused with its place named,
// and an agent the source has no path for stays parked.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "execute_checks.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/importer.hpp"

namespace mapfkc::test {
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
}  // namespace mapfkc::test

using namespace mapfkc;
using namespace mapfkc::test;

namespace {

std::string import_file(const std::string& name) {
  return std::string(MAPFKC_TEST_DATA) + "/import/" + name;
}

// `file` under tests/data/import, or "execute/..." for this part's own fixtures.
std::string data_file(const std::string& name) {
  return name.rfind("execute/", 0) == 0 ? std::string(MAPFKC_TEST_DATA) + "/" + name
                                        : import_file(name);
}

Plan imported(const std::string& kind, const std::string& file, const std::string& map,
              const std::string& scen = "") {
  import::ImportOptions options;
  if (!map.empty()) options.map = data_file(map);
  if (!scen.empty()) options.scen = data_file(scen);
  return import::find_importer(kind).read(data_file(file), options);
}

std::string refusal(const Plan& plan) {
  try {
    execute::execute_plan(plan, robot(0.5));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("execute imports: grid plans of every grid format execute and validate") {
  const struct {
    const char* kind;
    const char* file;
    const char* map;
    const char* scen;
  } samples[] = {
      {"lacam", "lacam_oriented.txt", "lorr.map", ""},
      {"lorr", "lorr_2023.json", "lorr.map", ""},
      {"lorr", "lorr_2024.json", "lorr.map", ""},
      {"lorr", "lorr_2026.json", "lorr.map", ""},
      {"lorr", "lorr_mapf.json", "lorr.map", ""},
      {"tracker", "tracker.csv", "lorr.map", "lorr-even-1.scen"},
      {"tracker", "tracker.txt", "lorr.map", "lorr-even-1.scen"},
      {"eecbs", "eecbs/paths.txt", "libmrp/input.yaml", ""},
      {"libmrp", "execute/libmrp_schedule.yaml", "libmrp/input.yaml", ""},
      {"ccbs", "ccbs/kinematic.xml", "ccbs/map.xml", ""},
      {"lacam", "execute/follow.txt", "execute/open4.map", ""},
  };
  for (const auto& s : samples) {
    CAPTURE(s.file);
    const Plan source = imported(s.kind, s.file, s.map, s.scen);
    for (double radius : {0.3, 0.5}) {
      execute::ExecuteOptions o = robot(radius);
      check_executed(source, execute::execute_plan(source, o));
      o.delays = {0.5, 2.0, 4};
      check_executed(source, execute::execute_plan(source, o));
    }
  }
}

TEST_CASE(
    "execute imports: a LoRR swap deadlocks, off-grid plans are refused, pathless agents park") {
  const execute::ExecuteResult swap =
      execute::execute_plan(imported("lorr", "lorr_collide.json", "lorr.map"), robot(0.5));
  CHECK_FALSE(swap.complete);
  REQUIRE(swap.deadlocks.size() == 1);
  CHECK(swap.deadlocks[0].agent_ids == std::vector<int>{0, 1});
  CHECK(contains(refusal(imported("ccbs", "ccbs/log.xml", "")),
                 "/agents/1/states/3: agent 1: moves diagonally from (0, 3) to (2, 2)"));
  CHECK(contains(refusal(imported("aasipp", "aasipp/log.xml", "")), "moves diagonally"));
  // libMRP's schedule has no path for agent 2: the importer keeps it as one
  // state at its start (planner.without_path), and the executor parks it
  // there, stuck, while the others drive.
  const Plan unfinished = imported("libmrp", "libmrp/schedule.yaml", "libmrp/input.yaml");
  const execute::ExecuteResult parked = execute::execute_plan(unfinished, robot(0.5));
  CHECK_FALSE(parked.complete);
  CHECK(parked.stats.parked_ids == std::vector<int>{2});
  CHECK(std::find(parked.stats.stuck_ids.begin(), parked.stats.stuck_ids.end(), 2) !=
        parked.stats.stuck_ids.end());
}
