// import/tracker_import.hpp: MAPF Tracker solution plans, as downloaded
// (results CSV) or pasted (one run-length string per line).
#include <doctest/doctest.h>

#include <string>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/limits.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/tracker_import.hpp"

using namespace mapfkc;
using namespace mapfkc::import;

namespace {

const std::string kData = std::string(MAPFKC_TEST_DATA) + "/import/";

MapRef lorr_map() { return map_ref_from_file(kData + "lorr.map"); }

std::vector<ScenEntry> scen() { return read_scen(kData + "lorr-even-1.scen"); }

std::string error_of(const std::string& text, std::optional<int> agents = std::nullopt) {
  try {
    parse_tracker_solution(text, "plan.csv", lorr_map(), scen(), {agents, "lorr-even-1.scen"}, 1.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("import tracker: run-length moves from the scenario's starts, u = row + 1, d = row - 1") {
  const Plan plan =
      read_tracker_solution(kData + "tracker.txt", lorr_map(), kData + "lorr-even-1.scen", {}, 1.0);
  CHECK(plan.model.radius_m == import::defaults::kClassicalRadius);
  CHECK(plan.model.turn_time_s == 0.0);
  REQUIRE(plan.agents.size() == 3);
  // "d2l" from (4, 1): to row 0 (Tracker's d is row - 1), then two cells left,
  // ending on its goal (2, 0).
  const std::vector<State> c{{0, 4, 1, 270, 0}, {0, 4, 1, 270, 1}, {1, 4, 0, 270, 1},
                             {1, 4, 0, 270, 0}, {1, 4, 0, 180, 0}, {1, 4, 0, 180, 1},
                             {2, 3, 0, 180, 1}, {3, 2, 0, 180, 1}, {3, 2, 0, 180, 0}};
  CHECK(plan.agents[2].states == c);
  CHECK(plan.agents[2].goal == Point{2, 0});
}

TEST_CASE("import tracker: the results CSV row is chosen by the scenario name and agent count") {
  const Plan from_csv =
      read_tracker_solution(kData + "tracker.csv", lorr_map(), kData + "lorr-even-1.scen", {}, 1.0);
  const Plan from_txt =
      read_tracker_solution(kData + "tracker.txt", lorr_map(), kData + "lorr-even-1.scen", {}, 1.0);
  REQUIRE(from_csv.agents.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) CHECK(from_csv.agents[i].states == from_txt.agents[i].states);
  // The single-instance download: an "agents" column and a "path" column.
  const std::string single = "\"agents\",\"solution_cost\",\"path\"\n\"3\",\"7\",\"ru\nur\nd2l\"\n";
  CHECK(error_of(single).empty());
  CHECK(tracker_recognises(single));
  CHECK(tracker_recognises("5r2d3w\nrrd\n"));
  CHECK_FALSE(tracker_recognises("{\"actionModel\":1}"));
}

TEST_CASE("import tracker: malformed plans name the line and column") {
  CHECK(error_of("rd\ndx\nu2l\n").find("plan.csv: line 2, column 2: expected a move") !=
        std::string::npos);
  CHECK(error_of("rd\n3\n").find("line 2, column 1: a count must be followed") !=
        std::string::npos);
  CHECK(error_of("0r\n").find("a count must be positive") != std::string::npos);
  CHECK(error_of("ru\nur\nd2l\n", 2).find("--scen-agents says 2") != std::string::npos);
  CHECK(error_of("r\nr\nr\nr\n").find("the scenario only 3") != std::string::npos);
  CHECK(error_of("99999999999r\n").find(std::to_string(limits::kMaxImportStates / 4) + " moves") !=
        std::string::npos);
  // A count is one run of decimal digits: one past the int64 range is too
  // large as well, one split by a space is two counts.
  CHECK(error_of("99999999999999999999r\n").find("line 1, column 1: the count is larger") !=
        std::string::npos);
  CHECK(error_of("1 2u\n").find("line 1, column 1: a count must be followed") != std::string::npos);
  CHECK(error_of("ru\nur\nd02l\n").empty());  // a leading 0 is a digit like any
  CHECK(error_of("a,b\n1,2\n").find("no solution_plan") != std::string::npos);
  CHECK(error_of("agents,solution_plan\n3,\"rd\n").find("line 2, column 3: a quoted field") !=
        std::string::npos);
  CHECK(error_of("agents,solution_plan\n2,\"ru\nur\nd2l\"\n").find("0 of the CSV's 1 rows") ==
        std::string::npos);
  CHECK(error_of("agents,solution_plan\n2,\"ru\nur\nd2l\"\n").find("its agents column says 2") !=
        std::string::npos);
  CHECK(error_of("map_name,scen_type,type_id,agents,solution_plan\nx,random,1,3,rd\n")
            .find("0 of the CSV's 1 rows match") != std::string::npos);
}
