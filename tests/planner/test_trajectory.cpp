// From the search's moves to plan states (one per constant-acceleration
// phase, speed jumps for the baseline) and to reservations.
#include "mapfkc/planner/trajectory.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using namespace mapfkc::planner;

namespace {

int transition_index(const SpeedTransitions& table, int from, int to) {
  for (const Transition& t : table.from(from)) {
    if (t.to == to) return table.index_of(t);
  }
  FAIL("no transition " << from << " -> " << to);
  return -1;
}

}  // namespace

TEST_CASE(
    "a 0 -> 0 move is written as the switch point and the arrival; a turn and a wait before it") {
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  Trajectory tr;
  tr.start = {2, 3};
  tr.start_dir = 0;
  tr.moves.push_back(
      {{2, 3}, 1, transition_index(table, 0, 0), 4.0});  // turn south (1 s), wait to 4 s
  normalize_times(tr, table, 1.0);
  CHECK(tr.arrival_s == doctest::Approx(6.0));
  const auto states = trajectory_states(tr, table, 1.0);
  REQUIRE(states.size() == 5);
  CHECK(states[0] == State{0, 2, 3, 0, 0});
  CHECK(states[1] == State{1, 2, 3, 90, 0});   // turned
  CHECK(states[2] == State{4, 2, 3, 90, 0});   // waited
  CHECK(states[3].t == doctest::Approx(5.0));  // the switch point at 1 m/s, half way
  CHECK(states[3].y == doctest::Approx(3.5));
  CHECK(states[3].v == doctest::Approx(1.0));
  CHECK(states[4] == State{6, 2, 4, 90, 0});
}

TEST_CASE("the trapezoid has two inner states, moves through cells keep their speed levels") {
  const SpeedTransitions slow = SpeedTransitions::kinematic(0.5, 1, 1, 0.25);
  Trajectory tr;
  tr.start = {0, 0};
  tr.moves.push_back({{0, 0}, 0, transition_index(slow, 0, 0), 0.0});
  normalize_times(tr, slow, 1.0);
  CHECK(trajectory_states(tr, slow, 1.0).size() == 4);

  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  Trajectory run;
  run.start = {0, 0};
  run.moves.push_back({{0, 0}, 0, transition_index(table, 0, 2), 0.0});  // to 1 m/s
  run.moves.push_back({{1, 0}, 0, transition_index(table, 2, 3), 2.0});  // to 1.5
  run.moves.push_back({{2, 0}, 0, transition_index(table, 3, 1), 2.8});  // down to 0.5 (d = 1)
  run.moves.push_back({{3, 0}, 0, transition_index(table, 1, 0), 3.8});  // stop
  normalize_times(run, table, 1.0);
  const auto states = trajectory_states(run, table, 1.0);
  REQUIRE(states.size() == 5);
  CHECK(states[1] == State{2, 1, 0, 0, 1});
  CHECK(states[2].v == 1.5);
  CHECK(states[3].v == 0.5);
  CHECK(states[4].x == 4.0);
  CHECK(states[4].v == 0.0);
  CHECK(run.arrival_s == doctest::Approx(2 + 0.8 + 1 + 4));
}

TEST_CASE("the fixed-speed baseline is written with speed jumps at starts and stops only") {
  const SpeedTransitions table = SpeedTransitions::fixed_speed(1.0);
  Trajectory tr;
  tr.start = {0, 0};
  tr.moves.push_back({{0, 0}, 0, 0, 0.0});
  tr.moves.push_back({{1, 0}, 0, 0, 1.0});  // straight on, no stop
  tr.moves.push_back({{2, 0}, 0, 0, 3.0});  // waits 1 s first
  normalize_times(tr, table, 1.0);
  const auto s = trajectory_states(tr, table, 1.0);
  const std::vector<State> expected{{0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}, {1, 1, 0, 0, 1},
                                    {2, 2, 0, 0, 1}, {2, 2, 0, 0, 0}, {3, 2, 0, 0, 0},
                                    {3, 2, 0, 0, 1}, {4, 3, 0, 0, 1}, {4, 3, 0, 0, 0}};
  CHECK(s == expected);
}

TEST_CASE("normalize_times snaps departures onto arrivals so that time never goes backwards") {
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  Trajectory tr;
  tr.start = {0, 0};
  tr.moves.push_back({{0, 0}, 0, transition_index(table, 0, 2), 0.0});
  tr.moves.push_back({{1, 0}, 0, transition_index(table, 2, 0), 2.0 + 1e-13});
  tr.moves.push_back({{2, 0}, 1, transition_index(table, 0, 0), 5.0 - 1e-13});  // turn ends at 5
  normalize_times(tr, table, 1.0);
  CHECK(tr.moves[1].depart_s == 2.0);
  CHECK(tr.moves[2].depart_s == 5.0);
  const auto s = trajectory_states(tr, table, 1.0);
  for (std::size_t k = 1; k < s.size(); ++k) CHECK(s[k].t >= s[k - 1].t);
}

TEST_CASE("a trajectory reserves its start from before time 0, its moves, and its goal for ever") {
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  const TransitionSweeps sweeps(table, 1.0);
  ReservationTable r(4, 1, 1.0);
  Trajectory tr;
  tr.start = {0, 0};
  tr.moves.push_back({{0, 0}, 0, transition_index(table, 0, 0), 3.0});
  tr.moves.push_back({{1, 0}, 0, transition_index(table, 0, 0), 5.0});
  normalize_times(tr, table, 1.0);
  reserve_trajectory(tr, table, sweeps, r);
  REQUIRE(r.reserved(0).size() == 1);
  CHECK(r.reserved(0)[0].begin < 0);
  CHECK(r.reserved(0)[0].end == doctest::Approx(5.0));
  REQUIRE(r.reserved(1).size() == 1);
  CHECK(r.reserved(1)[0].begin == doctest::Approx(3.0));
  CHECK(r.reserved(1)[0].end == doctest::Approx(7.0));
  REQUIRE(r.reserved(2).size() == 1);
  CHECK(r.reserved(2)[0] == TimeInterval{5.0, kInfinity});
  CHECK(r.reserved(3).empty());
}
