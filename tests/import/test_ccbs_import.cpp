#include <doctest/doctest.h>

#include <cmath>

#include "import_checks.hpp"
#include "mapfkc/import/ccbs_import.hpp"
#include "mapfkc/import/map_file.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

TEST_CASE("ccbs import: i is the row, j the column, unit speed, waits, the log's own map") {
  const Plan plan = read_ccbs_log(import_data("ccbs/log.xml"), std::nullopt);
  CHECK(plan.model == Model{std::sqrt(2.0) / 4.0, 1.0, std::nullopt, std::nullopt, 0.0});
  CHECK(plan.map.grid.rows().back() == ".....@");
  REQUIRE(plan.agents.size() == 2);
  // agent 0: two collinear sections at one speed are one move, no stop between.
  const std::vector<State>& a0 = plan.agents[0].states;
  CHECK(a0 ==
        std::vector<State>{
            {0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}, {3, 3, 0, 0, 1}, {5, 5, 0, 0, 1}, {5, 5, 0, 0, 0}});
  // agent 1 waits one second, turning towards its any-angle move.
  const std::vector<State>& a1 = plan.agents[1].states;
  CHECK(a1[1].t == 1.0);
  CHECK(a1[1].heading_deg == doctest::Approx(360.0 - std::atan2(1.0, 2.0) * 180.0 / M_PI));
  CHECK(plan.agents[1].start == Point{0, 3});
  CHECK(plan.agents[1].goal == Point{4, 2});
  CHECK(violation_types(plan).empty());
  validator::ValidatorOptions wide;
  wide.model.radius = 0.5;
  CHECK(violation_types(plan, wide).empty());
}

TEST_CASE("ccbs import: a head-on pair collides, the kinematic branch's headings are y-up") {
  const std::string map = import_data("import_grid.map");
  CHECK(violation_types(read_ccbs_log(import_data("ccbs/collide.xml"), map)) ==
        std::vector<std::string>{"collision"});
  const Plan kinematic = read_ccbs_log(import_data("ccbs/kinematic.xml"), map);
  REQUIRE(kinematic.agents.size() == 1);
  const std::vector<State>& s = kinematic.agents[0].states;
  CHECK(s.front() == State{0, 0, 2, 270, 0});  // 90 degrees y-up is north, 270 here
  CHECK(s[3] == State{2, 0, 0, 270, 0});       // a stop, then
  CHECK(s[4] == State{2, 0, 0, 0, 0});         // an instant turn east (turn_time 0)
  CHECK(violation_types(kinematic).empty());
  validator::ValidatorOptions slow_turns;
  slow_turns.model.turn_time = 1.0;
  CHECK(violation_types(kinematic, slow_turns) == std::vector<std::string>{"turn_rate"});
}

TEST_CASE("ccbs import: malformed logs name the line, column and element") {
  const std::string map = import_data("import_grid.map");
  CHECK(contains(input_error([&] { read_ccbs_log(import_data("ccbs/bad_attribute.xml"), map); }),
                 "bad_attribute.xml: line 6, column 17 (/root/log/agent/path/section): missing "
                 "attribute duration"));
  CHECK(contains(input_error([&] { read_ccbs_log(import_data("ccbs/bad_xml.xml"), map); }),
                 "bad_xml.xml: line 6, column 7: malformed XML"));
  CHECK(contains(input_error([&] {
                   parse_ccbs_log("<root><agent start_id='0' goal_id='2'/><log/></root>", "r.xml",
                                  read_map_file(map));
                 }),
                 "r.xml: line 1, column 7 (/root/agent): a roadmap (graphml) task"));
  CHECK(contains(input_error([&] { read_ccbs_log(import_data("ccbs/collide.xml"), std::nullopt); }),
                 "give the map with --map"));
  CHECK(contains(input_error([&] {
                   parse_ccbs_log(
                       "<root><log><agent><path><section start_i='0' start_j='0' goal_i='0' "
                       "goal_j='1' duration='1'/><section start_i='3' start_j='0' goal_i='0' "
                       "goal_j='0' duration='1'/></path></agent></log></root>",
                       "l.xml", read_map_file(import_data("import_grid.map")));
                 }),
                 "does not start where the one before ended"));
}
