// import/lacam_import.hpp with Kei18's orientation tokens, and the import
// limits (states counted as the solution becomes them).
#include <doctest/doctest.h>

#include <string>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/lacam_import.hpp"

using namespace mapfkc;
using namespace mapfkc::import;

namespace {

const std::string kData = std::string(MAPFKC_TEST_DATA) + "/import/";

MapRef lorr_map() { return map_ref_from_file(kData + "lorr.map"); }

std::string error_of(const std::string& text, double dt = 1.0) {
  try {
    parse_lacam_solution(text, "sol.txt", lorr_map(), dt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("import lacam orientations: X_PLUS east, Y_PLUS down, a quarter turn per timestep") {
  const Plan plan = read_lacam_solution(kData + "lacam_oriented.txt", lorr_map(), 1.0);
  CHECK(plan.model.turn_time_s == 1.0);
  REQUIRE(plan.agents.size() == 2);
  const std::vector<State> a{{0, 0, 2, 0, 0},  {0, 0, 2, 0, 1},  {1, 1, 2, 0, 1},
                             {1, 1, 2, 0, 0},  {2, 1, 2, 90, 0}, {2, 1, 2, 90, 1},
                             {3, 1, 3, 90, 1}, {3, 1, 3, 90, 0}};
  CHECK(plan.agents[0].states == a);
  // Kei18's visualizer files have no header; Y_MINUS faces up the rows.
  const Plan bare =
      parse_lacam_solution("0:(0,0,Y_MINUS),\n1:(0,0,X_MINUS),\n", "v.txt", lorr_map(), 1.0);
  CHECK(bare.agents[0].states == std::vector<State>{{0, 0, 0, 270, 0}, {1, 0, 0, 180, 0}});
  // Without tokens, turns stay instant (turn_time 0).
  CHECK(parse_lacam_solution("solution=\n0:(0,0),\n", "c.txt", lorr_map(), 1.0).model.turn_time_s ==
        0.0);
}

TEST_CASE("import lacam orientations: mixed or unknown tokens are refused at their column") {
  CHECK(error_of("solution=\n0:(0,2,X_PLUS),(1,2),\n")
            .find("line 2, column 16: positions with and without") != std::string::npos);
  CHECK(
      error_of("solution=\n0:(0,2,Z_PLUS),\n").find("line 2, column 8: expected an orientation") !=
      std::string::npos);
  CHECK(error_of("solution=\n0:(0,2,X_PLUS),\n1:(1,2),\n").find("line 3") != std::string::npos);
  CHECK(error_of("solution=\n0:(0,2,X_PLUS\n").find("expected ')'") != std::string::npos);
}

TEST_CASE("import lacam: dt outside [1e-6, 1e6] s is refused rather than written as inf") {
  CHECK(error_of("solution=\n0:(0,0),\n", 5e-324).find("between 1e-06 and 1e+06") !=
        std::string::npos);
  CHECK(error_of("solution=\n0:(0,0),\n", 1e308).find("between") != std::string::npos);
  CHECK(error_of("solution=\n0:(0,0),\n", 1e6).empty());
}
