// Issue 26, the importers' items: an importer reads every agent of the
// source or refuses the file naming what is missing; what mapfkc writes it
// reads back; work and memory follow what the input holds, not the numbers
// it states.
#include "import_checks.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/format/movingai.hpp"
#include "mapfkc/import/aasipp_import.hpp"
#include "mapfkc/import/ccbs_import.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/libmrp_import.hpp"
#include "mapfkc/import/lorr_import.hpp"
#include "mapfkc/import/map_file.hpp"
#include "mapfkc/import/tracker_import.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

namespace {

MapRef lorr_map() { return read_map_file(import_data("lorr.map")); }

std::string lorr_error(const std::string& text) {
  return input_error(
      [&] { parse_lorr_output(text, "out.json", lorr_map(), 1.0, LorrPaths::actual); });
}

}  // namespace

TEST_CASE("lorr: paths beyond teamSize, fewer starts, and teamSize 0, are refused") {
  // The start-kit's 2023 layout; teamSize 1 but two (colliding) paths.
  const std::string two_paths =
      "{\"actionModel\":\"MAPF_T\",\"teamSize\":1,\"start\":[[2,0,\"E\"]],"
      "\"actualPaths\":[\"F\",\"F\"]}";
  CHECK(contains(lorr_error(two_paths),
                 "/actualPaths: teamSize says 1 agents, the file has 2 paths"));
  // Starts beyond teamSize are read as the start kit does: the first
  // teamSize; fewer are refused.
  const std::string two_starts =
      "{\"actionModel\":\"MAPF_T\",\"teamSize\":1,\"start\":[[2,0,\"E\"],[2,1,\"E\"]],"
      "\"actualPaths\":[\"F\"]}";
  const Plan first = parse_lorr_output(two_starts, "out.json", lorr_map(), 1.0, LorrPaths::actual);
  REQUIRE(first.agents.size() == 1);
  CHECK(first.agents[0].start == Point{0, 2});
  const std::string no_start =
      "{\"actionModel\":\"MAPF_T\",\"teamSize\":2,\"start\":[[2,0,\"E\"]],"
      "\"actualPaths\":[\"F\",\"F\"]}";
  CHECK(
      contains(lorr_error(no_start), "/start: teamSize says 2 agents, the file has only 1 starts"));
  const std::string none =
      "{\"actionModel\":\"MAPF_T\",\"teamSize\":0,\"start\":[],\"actualPaths\":[]}";
  CHECK(contains(lorr_error(none), "/teamSize: must be between 1 and"));
}

TEST_CASE("ccbs: task agents missing from <log> come back without a path") {
  const std::string map = import_data("import_grid.map");
  const Plan plan = read_ccbs_log(import_data("ccbs/missing_agent.xml"), map);
  REQUIRE(plan.agents.size() == 3);
  CHECK(plan.planner["without_path"] == Json::array({2}));
  CHECK(violation_types(plan) == std::vector<std::string>{"goal"});
  // An empty <log>: every agent unplanned, not "feasible: 0 agents".
  const Plan empty =
      parse_ccbs_log("<root><agent start_i='0' start_j='0' goal_i='0' goal_j='2'/><log/></root>",
                     "e.xml", read_map_file(map));
  REQUIRE(empty.agents.size() == 1);
  CHECK(violation_types(empty) == std::vector<std::string>{"goal"});
  CHECK(contains(
      input_error([&] { parse_ccbs_log("<root><log/></root>", "e.xml", read_map_file(map)); }),
      "the log has no <agent>"));
}

TEST_CASE("libmrp: input agents missing from schedule come back without a path") {
  const Plan plan =
      read_lmrp_schedule(import_data("libmrp/partial.yaml"), import_data("libmrp/input.yaml"), 1.0);
  REQUIRE(plan.agents.size() == 3);
  CHECK(plan.planner["without_path"] == Json::array({1, 2}));
  CHECK(violation_types(plan) == std::vector<std::string>{"goal", "goal"});
  ScratchDir dir;
  write_file(dir / "empty.yaml", "schedule: {}\n");
  const Plan empty = read_lmrp_schedule(dir / "empty.yaml", import_data("libmrp/input.yaml"), 1.0);
  CHECK(empty.agents.size() == 3);
  CHECK(contains(input_error([&] {
                   read_lmrp_schedule(dir / "empty.yaml", import_data("import_grid.map"), 1.0);
                 }),
                 "the schedule has no agents"));
}

TEST_CASE("xml: coordinates, times and speeds beyond a plan's bounds are refused") {
  const MapRef map = read_map_file(import_data("import_grid.map"));
  auto log = [](const std::string& section) {
    return "<root><agent start_i='0' start_j='0' goal_i='0' goal_j='1'/><log><agent number='0'>"
           "<path>" +
           section + "</path></agent></log></root>";
  };
  CHECK(contains(input_error([&] {
                   parse_ccbs_log(log("<section start_i='0' start_j='0' goal_i='0' goal_j='1' "
                                      "duration='1e-300'/>"),
                                  "c.xml", map);
                 }),
                 "faster than a plan can hold"));
  CHECK(contains(input_error([&] {
                   parse_ccbs_log(log("<section start_i='0' start_j='0' goal_i='0' goal_j='0' "
                                      "duration='2e9'/>"),
                                  "c.xml", map);
                 }),
                 "the path's time beyond a plan's limit"));
  CHECK(contains(input_error([&] {
                   parse_ccbs_log(log("<section start_i='0' start_j='0' goal_i='0' goal_j='5e9' "
                                      "duration='1'/>"),
                                  "c.xml", map);
                 }),
                 "a coordinate beyond a plan's limit"));
}

TEST_CASE("xml: the agent limit applies to CCBS and AA-SIPP-m logs") {
  const MapRef map = read_map_file(import_data("import_grid.map"));
  std::string many = "<root><log>";
  for (std::size_t k = 0; k <= limits::kMaxAgents; ++k) {
    many += "<agent number='" + std::to_string(k) + "' start.x='0' start.y='0'/>";
  }
  many += "</log></root>";
  CHECK(contains(input_error([&] { parse_ccbs_log(many, "c.xml", map); }),
                 "more agents than the limit of 100000"));
  std::string sipp = "<root><log>";
  for (std::size_t k = 0; k <= limits::kMaxAgents; ++k) {
    sipp += "<agent id='" + std::to_string(k) +
            "' start.x='0' start.y='0' goal.x='0' goal.y='0' size='0.5' movespeed='1'/>";
  }
  sipp += "</log></root>";
  CHECK(contains(input_error([&] { parse_aasipp_log(sipp, "a.xml", map); }),
                 "more agents than the limit of 100000"));
}

TEST_CASE("tracker: a scenario for another map is refused") {
  ScratchDir dir;
  std::string scen = "version 1\n";
  for (int k = 0; k < 3; ++k) scen += "0\tbig.map\t999\t999\t0\t2\t1\t3\t2\n";
  write_file(dir / "big-even-1.scen", scen);
  const std::string message = input_error([&] {
    read_tracker_solution(import_data("tracker.txt"), lorr_map(), dir / "big-even-1.scen", {}, 1.0);
  });
  CHECK_MESSAGE(contains(message, "the scenario is for a 999x999 map, --map is 5x4"), message);
}

TEST_CASE("libmrp: a 49-million-step gap is one wait, read without expanding it") {
  const Plan plan =
      read_lmrp_schedule(import_data("libmrp/gap.yaml"), import_data("import_grid.map"), 1.0);
  REQUIRE(plan.agents.size() == 1);
  const std::vector<State>& s = plan.agents[0].states;
  CHECK(s.size() == 5);  // start, end of the wait, start of the move, arrival, stop
  CHECK(s.back().t == 49000000.0);
  CHECK(s.back().x == 1.0);
  // The same schedule at dt 100 would end past the 1e9 s a plan may hold.
  CHECK(contains(input_error([] {
                   read_lmrp_schedule(import_data("libmrp/gap.yaml"),
                                      import_data("import_grid.map"), 100.0);
                 }),
                 "beyond a plan's limit"));
}

TEST_CASE("auto: a CCBS kinematic log with size and movespeed is read as CCBS") {
  ScratchDir dir;
  write_file(dir / "kin.xml",
             "<root><log><agent number='0' size='0.3' movespeed='1'><path duration='2'>"
             "<section start.x='0' start.y='0' goal.x='2' goal.y='0' duration='2'/></path>"
             "</agent></log></root>");
  CHECK(detect_importer(dir / "kin.xml").name == "ccbs");
  CHECK(detect_importer(import_data("aasipp/log.xml")).name == "aasipp");
}

TEST_CASE("xml: elements no importer reads are refused before the DOM is built") {
  // A DOM of 40 MB of `<a/>` is many times the text; refused after a scan of it.
  std::string log = "<root><agent start_i='0' start_j='0' goal_i='0' goal_j='1'/><log>";
  for (int k = 0; k < 1000001; ++k) log += "<a/>";
  log += "</log></root>";
  const MapRef map = read_map_file(import_data("import_grid.map"));
  CHECK(contains(input_error([&] { parse_ccbs_log(log, "big.xml", map); }),
                 "big.xml: more than 1000000 elements that no importer reads (e.g. <a>)"));
  // The readers' own elements are not counted: a log of the same size in
  // sections is read (here refused later, for its sections' content only).
  std::string sections = "<root><log><agent number='0'><path>";
  for (int k = 0; k < 1000001; ++k) sections += "<hplevel/>";
  sections += "</path></agent></log></root>";
  CHECK_FALSE(contains(input_error([&] { parse_ccbs_log(sections, "s.xml", map); }),
                       "elements that no importer reads"));
}
