// The layouts real tools write, each on a small file written for
// the test in the tool's own layout: the file names the tool, branch and
// writer it follows. A solution its source calls valid is feasible here
// under the source's own assumptions.
#include <cmath>

#include "import_checks.hpp"
#include "mapfkc/format/movingai.hpp"
#include "mapfkc/import/aasipp_import.hpp"
#include "mapfkc/import/ccbs_import.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/lacam_import.hpp"
#include "mapfkc/import/libmrp_import.hpp"
#include "mapfkc/import/map_file.hpp"
#include "mapfkc/import/paths_import.hpp"
#include "mapfkc/import/tracker_import.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

namespace {

const std::string kBom = "\xEF\xBB\xBF";

std::vector<double> ends_of(const Plan& plan) {
  std::vector<double> ends;
  for (const PlanAgent& a : plan.agents) ends.push_back(a.states.back().t);
  return ends;
}

}  // namespace

TEST_CASE("tracker: u is row + 1, as the Tracker's server and PlanViz read it") {
  // Tracker's solution strings (mapf-tracker server: submitted u/d are
  // swapped before its validator, whose u is y - 1). From (1, 0) on a 3x3
  // grid "u" reaches row 1 and "d" from (1, 2) reaches row 1.
  ScratchDir dir;
  write_file(dir / "m.map", "type octile\nheight 3\nwidth 3\nmap\n...\n...\n...\n");
  write_file(dir / "m-even-1.scen",
             "version 1\n0\tm.map\t3\t3\t1\t0\t1\t1\t1\n0\tm.map\t3\t3\t0\t2\t0\t1\t1\n");
  write_file(dir / "plan.txt", "u\nd\n");
  const Plan plan = read_tracker_solution(dir / "plan.txt", map_ref_from_file(dir / "m.map"),
                                          dir / "m-even-1.scen", {}, 1.0);
  REQUIRE(plan.agents.size() == 2);
  CHECK(plan.agents[0].states.back().y == 1.0);
  CHECK(plan.agents[1].states.back().y == 1.0);
  CHECK(violation_types(plan).empty());  // both reach their goals
}

TEST_CASE("ccbs: sections under <hplevel> with length (CCBS_Focal, CCBS-graphs, CCBS-kc)") {
  const std::string map = import_data("import_grid.map");
  const Plan focal = read_ccbs_log(import_data("ccbs/focal_log.xml"), map);
  REQUIRE(focal.agents.size() == 2);
  CHECK(focal.planner.find("without_path") == focal.planner.end());
  CHECK(ends_of(focal) == std::vector<double>{4.0, 4.0});
  CHECK(focal.agents[0].states.back().x == 4.0);
  CHECK(focal.agents[1].states.back().x == 0.0);
  CHECK(focal.model.radius_m == kCcbsRadius);
  CHECK(violation_types(focal).empty());  // rows 0 and 2: they never meet
  CHECK(detect_importer(import_data("ccbs/focal_log.xml")).name == "ccbs");

  const Plan kc = read_ccbs_log(import_data("ccbs/kc_log.xml"), map);
  REQUIRE(kc.agents.size() == 1);
  CHECK(kc.agents[0].states.back().t == doctest::Approx(5.0));
  CHECK(kc.agents[0].states.back().x == 2.0);
  CHECK(kc.model.radius_m == 0.3);     // <defaultparameters size>
  CHECK(kc.model.turn_time_s == 0.5);  // rotationspeed 1: 180 degrees a second
  CHECK(violation_types(kc).empty());
  CHECK(detect_importer(import_data("ccbs/kc_log.xml")).name == "ccbs");
}

TEST_CASE("eecbs and libmrp: corner following is legal at radius sqrt(2)/4") {
  // Agent 1 enters (0, 1) as agent 0 leaves it round the corner: legal for
  // EECBS/CBSH2-RTC/PBS/LNS and libMRP (vertex and swap conflicts only).
  ScratchDir dir;
  write_file(dir / "g.map", "type octile\nheight 2\nwidth 2\nmap\n..\n..\n");
  write_file(dir / "paths.txt", "Agent 0: (0,1)->(1,1)->\nAgent 1: (0,0)->(0,1)->\n");
  const Plan paths = read_agent_paths(dir / "paths.txt", read_map_file(dir / "g.map"), 1.0);
  CHECK(paths.model.radius_m == import::defaults::kClassicalRadius);
  CHECK(violation_types(paths).empty());
  write_file(dir / "s.yaml",
             "schedule:\n  agent0:\n    - {x: 1, y: 0, t: 0}\n    - {x: 1, y: 1, t: 1}\n"
             "  agent1:\n    - {x: 0, y: 0, t: 0}\n    - {x: 1, y: 0, t: 1}\n");
  const Plan lmrp = read_lmrp_schedule(dir / "s.yaml", dir / "g.map", 1.0);
  CHECK(lmrp.model.radius_m == import::defaults::kClassicalRadius);
  CHECK(violation_types(lmrp).empty());
}

TEST_CASE("a UTF-8 BOM is read, and recognised by auto, in every text format") {
  // PlanViz commits its Tracker CSV with a BOM; Windows editors add one to any file.
  ScratchDir dir;
  write_file(dir / "m.map", kBom + "type octile\nheight 3\nwidth 5\nmap\n.....\n.@.@.\n.....\n");
  CHECK(read_map_file(dir / "m.map").grid.width() == 5);
  write_file(dir / "m.scen", kBom + "version 1\n0\tm.map\t5\t3\t0\t0\t1\t0\t1\n");
  CHECK(read_scen(dir / "m.scen").size() == 1);
  write_file(dir / "tracker.csv",
             kBom + "map_name,scen_type,type_id,agents,solution_plan\nm,even,1,1,r\n");
  CHECK(detect_importer(dir / "tracker.csv").name == "tracker");
  write_file(dir / "lacam.txt", kBom + "agents=1\nsolution=\n0:(0,0),\n1:(1,0),\n");
  CHECK(detect_importer(dir / "lacam.txt").name == "lacam");
  CHECK(read_lacam_solution(dir / "lacam.txt", read_map_file(dir / "m.map"), 1.0).agents.size() ==
        1);
  write_file(dir / "paths.txt", kBom + "Agent 0: (0,0)->(0,1)->\n");
  CHECK(detect_importer(dir / "paths.txt").name == "eecbs");
  CHECK(read_agent_paths(dir / "paths.txt", read_map_file(dir / "m.map"), 1.0).agents.size() == 1);
  write_file(dir / "s.yaml", kBom + "schedule:\n  agent0:\n    - {x: 0, y: 0, t: 0}\n");
  CHECK(detect_importer(dir / "s.yaml").name == "libmrp");
}

TEST_CASE("a MovingAI map without its type line (Kei18's mapf-visualizer tunnel.map)") {
  // tunnel.map starts at `height`, as lacam's own reader accepts.
  const MapRef map = read_map_file(import_data("tunnel_style.map"));
  CHECK(map.grid.width() == 5);
  CHECK(map.grid.height() == 3);
  CHECK(map_file_kind("height 3\nwidth 5\nmap\n") == MapFileKind::movingai);
  CHECK(contains(input_error([] { parse_movingai_map("hello 1\n", "x.map"); }),
                 "does not begin with 'type <value>' or 'height <value>'"));
}

TEST_CASE("aasipp: the different_agent_sizes layout (task in <map>, <hplevel>, finish.x)") {
  const Plan plan = read_aasipp_log(import_data("aasipp/old_log.xml"), std::nullopt);
  REQUIRE(plan.agents.size() == 2);
  CHECK(plan.model.radius_m == 0.5);  // agent 0 has no <size>: the writer's default
  REQUIRE(plan.agents[1].model.has_value());
  CHECK(plan.agents[1].model->radius_m == 0.3);  // the <size> after agent 0's finishy is agent 1's
  CHECK(plan.agents[1].states.back().t == 5.0);
  CHECK(plan.agents[1].goal == Point{0, 2});
  CHECK(violation_types(plan).empty());
  CHECK(detect_importer(import_data("aasipp/old_log.xml")).name == "aasipp");
}

TEST_CASE("an imported agent's cost is when it reaches its goal for good") {
  // lacam pads every agent to the makespan: agent 0 arrives at t = 1, then waits.
  ScratchDir dir;
  write_file(dir / "m.map", "type octile\nheight 1\nwidth 4\nmap\n....\n");
  write_file(dir / "lacam.txt",
             "agents=2\nsolution=\n0:(0,0),(3,0),\n1:(1,0),(2,0),\n"
             "2:(1,0),(1,0),\n3:(1,0),(0,0),\n");
  const Plan plan = read_lacam_solution(dir / "lacam.txt", read_map_file(dir / "m.map"), 1.0);
  REQUIRE(plan.agents.size() == 2);
  CHECK(plan.agents[0].states.back().t == 3.0);  // the plan keeps the final wait
  CHECK(arrival_time(plan.agents[0]) == 1.0);
  CHECK(arrival_time(plan.agents[1]) == 3.0);
  // Passing the goal earlier does not count: the arrival is the last one.
  PlanAgent back_and_forth;
  back_and_forth.goal = {0, 0};
  back_and_forth.states = {{0, 0, 0, 0, 0},   {0, 0, 0, 0, 1},   {1, 1, 0, 0, 1},
                           {1, 1, 0, 0, 0},   {1, 1, 0, 180, 0}, {1, 1, 0, 180, 1},
                           {2, 0, 0, 180, 1}, {2, 0, 0, 180, 0}, {5, 0, 0, 180, 0}};
  CHECK(arrival_time(back_and_forth) == 2.0);
  back_and_forth.goal = {1, 0};  // never ends there: its last state
  CHECK(arrival_time(back_and_forth) == 5.0);
}
