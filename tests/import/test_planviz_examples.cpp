// Real files of the League of Robot Runners' PlanViz (its example folder at
// commit c03a1d6, MIT licence, tests/data/import/planviz/): the importer
// checks added to refuse incomplete files must let these through, and
// each is feasible under its source's own model.
#include <algorithm>
#include <string>

#include "import_checks.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/lorr_import.hpp"
#include "mapfkc/import/map_file.hpp"
#include "mapfkc/import/tracker_import.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

namespace {

std::string planviz(const std::string& name) { return import_data("planviz/" + name); }

double sum_of_costs(const Plan& plan) {
  double sum = 0;
  for (const PlanAgent& agent : plan.agents) sum += arrival_time(agent);
  return sum;
}

double makespan(const Plan& plan) {
  double end = 0;
  for (const PlanAgent& agent : plan.agents) end = std::max(end, arrival_time(agent));
  return end;
}

}  // namespace

TEST_CASE(
    "planviz: the 2023 MAPF example (300 agents, 409 starts) reads the first teamSize starts") {
  const Plan plan =
      read_lorr_output(planviz("mapf_plan_example.json"),
                       read_map_file(planviz("random-32-32-20.map")), 1.0, LorrPaths::actual);
  REQUIRE(plan.agents.size() == 300);
  CHECK(plan.planner["action_model"] == "MAPF");
  CHECK(plan.agents[0].start == Point{5, 16});  // "start"[0] is [16, 5, "N/A"]: row 16, column 5
  CHECK(plan.model.turn_time_s == 0.0);
  // "AllValid": "Yes", "sumOfCost": 9647, "makespan": 59 in the file.
  CHECK(violation_types(plan).empty());
  CHECK(sum_of_costs(plan) == 9647.0);
  CHECK(makespan(plan) == 59.0);
}

TEST_CASE("planviz: the warehouse examples of 2023, 2024 and 2026 are feasible as executed") {
  const MapRef map = read_map_file(planviz("warehouse_small.map"));
  for (const auto& [file, agents] :
       {std::pair{"warehouse_small_2023.json", 60}, std::pair{"warehouse_small_2024.json", 20},
        std::pair{"warehouse_small_2026.json", 200}}) {
    CAPTURE(file);
    const Plan plan = read_lorr_output(planviz(file), map, 1.0, LorrPaths::actual);
    CHECK(plan.agents.size() == static_cast<std::size_t>(agents));
    CHECK(plan.planner["action_model"] == "MAPF_T");
    CHECK(violation_types(plan).empty());
  }
}

TEST_CASE("planviz: its Tracker CSVs, the 300-agent solution and the table of small runs") {
  const MapRef map = read_map_file(planviz("random-32-32-20.map"));
  // The same instance as mapf_plan_example.json, as the Tracker publishes it.
  const Plan big = read_tracker_solution(planviz("random-32-32-20_random_1_300.csv"), map,
                                         planviz("random-32-32-20-random-1.scen"), {}, 1.0);
  REQUIRE(big.agents.size() == 300);
  CHECK(violation_types(big).empty());
  CHECK(sum_of_costs(big) == 9647.0);  // its "solution_cost"
  // The results table has rows of two scenarios and five sizes each.
  for (const char* scen : {"random-32-32-20-random-1.scen", "random-32-32-20-even-1.scen"}) {
    for (int n = 1; n <= 5; ++n) {
      CAPTURE(scen);
      CAPTURE(n);
      const Plan row =
          read_tracker_solution(planviz("random-32-32-20.csv"), map, planviz(scen), n, 1.0);
      CHECK(row.agents.size() == static_cast<std::size_t>(n));
      CHECK(violation_types(row).empty());
    }
  }
  CHECK(contains(input_error([&] {
                   read_tracker_solution(planviz("random-32-32-20.csv"), map,
                                         planviz("random-32-32-20-even-1.scen"), {}, 1.0);
                 }),
                 "5 of the CSV's 10 rows match the scenario; name the row with --scen"));
}
