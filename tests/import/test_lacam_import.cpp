#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <string>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/import/lacam_import.hpp"
#include "mapfkc/validator/validator.hpp"
#include "validator/plan_builder.hpp"

using namespace mapfkc;
using namespace mapfkc::import;

namespace {

const std::string kData = std::string(MAPFKC_TEST_DATA) + "/validator/";

MapRef small_map() { return map_ref_from_file(kData + "small.map"); }

/// The message of the InputError that importing `text` throws ("" if none).
std::string import_error(const std::string& text) {
  try {
    parse_lacam_solution(text, "solution.txt", small_map(), 1.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("validator lacam import: a classical plan becomes speed jumps, instant turns and waits") {
  const Plan plan = read_lacam_solution(kData + "lacam_small.txt", small_map(), 1.0);
  REQUIRE(plan.agents.size() == 3);
  CHECK(plan.model.radius_m == import::defaults::kClassicalRadius);
  CHECK(plan.model.v_max == 1.0);
  CHECK_FALSE(plan.model.a_max.has_value());
  CHECK_FALSE(plan.model.d_max.has_value());
  CHECK(plan.model.turn_time_s == 0.0);
  CHECK(plan.planner["imported"] == "lacam");
  CHECK(plan.planner["solver"] == "LaCAM");

  // Agent 0: east along row 0, start and stop as speed jumps, then waits.
  const std::vector<State> expected0{{0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}, {1, 1, 0, 0, 1},
                                     {2, 2, 0, 0, 1}, {3, 3, 0, 0, 1}, {4, 4, 0, 0, 1},
                                     {5, 5, 0, 0, 1}, {5, 5, 0, 0, 0}, {6, 5, 0, 0, 0}};
  CHECK(plan.agents[0].states == expected0);
  CHECK(plan.agents[0].start == Point{0, 0});
  CHECK(plan.agents[0].goal == Point{5, 0});

  // Agent 1 waits, goes east, turns south and east at once (instant turns).
  const std::vector<State>& s1 = plan.agents[1].states;
  CHECK(s1.front() == State{0, 0, 2, 0, 0});
  CHECK(s1[1] == State{1, 0, 2, 0, 0});
  const std::vector<State> turn{
      {3, 2, 2, 0, 1}, {3, 2, 2, 0, 0}, {3, 2, 2, 90, 0}, {3, 2, 2, 90, 1}};
  CHECK(std::search(s1.begin(), s1.end(), turn.begin(), turn.end()) != s1.end());

  // Agent 2 turns from north to west during its one-step wait at (5, 1).
  const std::vector<State>& s2 = plan.agents[2].states;
  const std::vector<State> wait_turn{{2, 5, 1, 270, 0}, {3, 5, 1, 180, 0}, {3, 5, 1, 180, 1}};
  CHECK(std::search(s2.begin(), s2.end(), wait_turn.begin(), wait_turn.end()) != s2.end());
}

TEST_CASE("validator lacam import: feasible under the classical model, not under real limits") {
  const Plan plan = read_lacam_solution(kData + "lacam_small.txt", small_map(), 1.0);
  // No limits given: the plan is judged by its own classical model.
  const Report classical = validator::validate(plan);
  CHECK(classical.valid);
  CHECK(classical.violations.empty());

  validator::ValidatorOptions real;
  real.model.a_max = 1.0;
  real.model.d_max = 1.0;
  real.model.turn_time = 1.0;
  const Report report = validator::validate(plan, real);
  CHECK_FALSE(report.valid);
  // Every start is a speed jump up, every stop one down: 6 of each.
  CHECK(test::of_type(report, ViolationType::acceleration).size() == 6);
  CHECK(test::of_type(report, ViolationType::deceleration).size() == 6);
  // Agent 1's two turns without a wait are instant; agent 2 turns 90 degrees
  // in its 1 s wait, exactly turn_time.
  const auto turns = test::of_type(report, ViolationType::turn_rate);
  REQUIRE(turns.size() == 2);
  CHECK(turns[0].agents == std::vector<int>{1});
  CHECK(turns[0].t == 3.0);
  CHECK(turns[1].t == 4.0);
  CHECK(report.violations.size() == 14);
  CHECK(report.overridden == std::vector<std::string>{"a_max", "d_max", "turn_time"});

  // A slower turn makes agent 2's wait too short as well.
  real.model.turn_time = 2.0;
  CHECK(test::of_type(validator::validate(plan, real), ViolationType::turn_rate).size() == 3);
  // At dt = 0.5 s the plan moves at 2 m/s: too fast for v_max 1.5.
  const Plan fast = read_lacam_solution(kData + "lacam_small.txt", small_map(), 0.5);
  validator::ValidatorOptions slow;
  slow.model.v_max = 1.5;
  CHECK_FALSE(test::of_type(validator::validate(fast, slow), ViolationType::speed).empty());
}

TEST_CASE("validator lacam import: pibt2-style files without starts, goals or spaces") {
  const Plan plan = parse_lacam_solution(
      "instance=x.txt\nagents=2\nsolution=\n0:(0,0),(5,3),\n1:(1,0),(5,3),\n2:(2,0),(5,3)\n",
      "pibt.txt", small_map(), 2.0);
  REQUIRE(plan.agents.size() == 2);
  CHECK_FALSE(plan.agents[0].start.has_value());
  CHECK(plan.agents[0].goal == Point{2, 0});
  CHECK(plan.agents[1].states.size() == 2);  // waits from 0 to 4 s
  CHECK(plan.agents[1].states.back() == State{4, 5, 3, 0, 0});
  CHECK(plan.model.v_max == 0.5);
  // Spaces around items are allowed too.
  CHECK(import_error("solution=\n0: (0,0), (1, 0) ,\n1:(0,1),(1,1)\n").empty());
}

TEST_CASE("validator lacam import: refuses what is not a classical solution, naming the line") {
  CHECK(import_error("agents=1\nhello\nsolution=\n0:(0,0)\n").find("line 2, column 1") !=
        std::string::npos);
  CHECK(import_error("agents=1\n").find("no 'solution=' line") != std::string::npos);
  CHECK(import_error("solution=\n").find("no timesteps") != std::string::npos);
  CHECK(import_error("solution=\n0:(0,0),(1,0)\n1:(0,0)\n").find("line 3") != std::string::npos);
  CHECK(import_error("agents=3\nsolution=\n0:(0,0),(1,0)\n").find("'agents=' says 3") !=
        std::string::npos);
  CHECK(import_error("goals=(0,0),\nsolution=\n0:(0,0),(1,0)\n").find("line 3") !=
        std::string::npos);
  // A jump of two cells between timesteps.
  const std::string jump = import_error("solution=\n0:(0,0),(0,3)\n1:(2,0),(0,3)\n");
  CHECK(jump.find("line 3, column 3") != std::string::npos);
  CHECK(jump.find("at most one cell per step") != std::string::npos);
  // Diagonal steps are not classical moves either.
  CHECK(import_error("solution=\n0:(0,0)\n1:(1,1)\n").find("line 3") != std::string::npos);
  // Outside the 6x4 map.
  CHECK(import_error("solution=\n0:(6,0)\n").find("outside the 6x4 map") != std::string::npos);
  CHECK(import_error("solution=\n0:(-1,0)\n").find("line 2, column 3") != std::string::npos);
  // Broken shapes.
  CHECK(import_error("solution=\n0:(0,0\n").find("line 2") != std::string::npos);
  CHECK(import_error("solution=\n0:(a,0)\n").find("expected an integer") != std::string::npos);
  CHECK(import_error("solution=\n(0,0)\n").find("line 2") != std::string::npos);
  CHECK(import_error("solution=\n1:(0,0)\n").find("expected timestep 0") != std::string::npos);
  CHECK(import_error("solution=\n0:(0,0) (1,0)\n").find("expected ','") != std::string::npos);
  CHECK(import_error("solution=\n0:\n").find("expected positions") != std::string::npos);
  CHECK(import_error("solution=extra\n0:(0,0)\n").find("line 1") != std::string::npos);
  // And the timestep length must be positive.
  CHECK_THROWS_AS(parse_lacam_solution("solution=\n0:(0,0)\n", "s.txt", small_map(), 0.0),
                  InputError);
}

TEST_CASE("validator lacam import: random text is refused with InputError, never worse") {
  const std::string alphabet = "0123456789(),:=- \nsolution=agents=starts=";
  std::mt19937_64 rng(5);
  int accepted = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = trial % 2 == 0 ? "solution=\n" : "";
    const std::size_t length = rng() % 60;
    for (std::size_t i = 0; i < length; ++i) text += alphabet[rng() % alphabet.size()];
    try {
      const Plan plan = parse_lacam_solution(text, "random.txt", small_map(), 1.0);
      ++accepted;
      CHECK_FALSE(plan.agents.empty());
    } catch (const InputError&) {
    }
  }
  CHECK(accepted < 3000);
}
