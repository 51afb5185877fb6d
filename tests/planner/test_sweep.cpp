// Sweeping intervals: exact, and equal to what sampling the motion finds.
#include <algorithm>
#include <cmath>

#include "mapfkc/planner/sweep.hpp"
#include "test_support.hpp"

using namespace mapfkc::planner;

namespace {

// Position along the move at time t (the phases are constant acceleration).
double distance_at(const std::vector<Phase>& phases, double t) {
  for (const Phase& p : phases) {
    if (t > p.t_end && &p != &phases.back()) continue;
    const double dt = std::clamp(t - p.t_begin, 0.0, p.t_end - p.t_begin);
    const double a = (p.v_end - p.v_begin) / (p.t_end - p.t_begin);
    return p.s_begin + p.v_begin * dt + a * dt * dt / 2;
  }
  return phases.back().s_end;
}

// Samples the move finely and checks every cell near it: swept at a sample
// time iff the sweep interval holds it (away from the boundaries).
void check_against_sampling(const std::vector<Phase>& phases, double reach) {
  const auto swept = sweep_move(phases, reach);
  const double duration = phases.back().t_end;
  const int k = static_cast<int>(std::ceil(reach)) + 1;
  for (int along = -k; along <= k + 1; ++along) {
    for (int side = -k; side <= k; ++side) {
      const auto it = std::find_if(swept.begin(), swept.end(), [&](const SweptCell& s) {
        return s.cell == CellOffset{along, side};
      });
      for (int i = 1; i < 400; ++i) {
        const double t = duration * i / 400.0;
        const double s = distance_at(phases, t);
        const double dist = std::hypot(s - along, double(side));
        if (std::abs(dist - reach) < 1e-6) continue;
        const bool inside = it != swept.end() && t > it->t_begin - 1e-9 && t < it->t_end + 1e-9;
        CAPTURE(along);
        CAPTURE(side);
        CAPTURE(t);
        CHECK(inside == (dist < reach));
      }
    }
  }
}

}  // namespace

TEST_CASE("r = 0.5: a move sweeps exactly its two cells, for its whole duration") {
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  for (const Transition& t : table.all()) {
    const auto swept = sweep_move(t.phases, 1.0);
    REQUIRE(swept.size() == 2);
    CHECK(swept[0].cell == CellOffset{0, 0});
    CHECK(swept[1].cell == CellOffset{1, 0});
    for (const SweptCell& s : swept) {
      CHECK(s.t_begin == 0.0);
      CHECK(s.t_end == doctest::Approx(t.duration_s).epsilon(1e-12));
    }
  }
  CHECK(rest_footprint(1.0) == std::vector<CellOffset>{{0, 0}});
}

TEST_CASE(
    "the sweep matches a fine sampling of the motion, for every transition and several radii") {
  const SpeedTransitions kinematic = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  const SpeedTransitions trapezoid = SpeedTransitions::kinematic(0.5, 1, 1, 0.25);
  const SpeedTransitions fixed = SpeedTransitions::fixed_speed(1.0);
  for (double reach : {1.0, 1.2, 1.5, 2.4}) {
    CAPTURE(reach);
    for (const SpeedTransitions* table : {&kinematic, &trapezoid, &fixed}) {
      for (const Transition& t : table->all()) check_against_sampling(t.phases, reach);
    }
  }
}

TEST_CASE("wider disks: the rest footprint holds every cell centre closer than 2r") {
  CHECK(rest_footprint(1.2).size() == 5);  // the four neighbours
  CHECK(rest_footprint(1.5).size() == 9);  // and the diagonals (sqrt 2 < 1.5)
  CHECK(rest_footprint(2.0).size() == 9);  // 2 itself is touching, not overlapping
  CHECK(rest_footprint(2.01).size() == 13);
}

TEST_CASE("time_at_distance inverts the motion of each phase") {
  const SpeedTransitions table = SpeedTransitions::kinematic(3, 1.5, 1, 0.25);
  for (const Transition& t : table.all()) {
    for (int i = 0; i <= 50; ++i) {
      const double s = kCellM * i / 50.0;
      CHECK(distance_at(t.phases, time_at_distance(t.phases, s)) ==
            doctest::Approx(s).epsilon(1e-9));
    }
  }
}
