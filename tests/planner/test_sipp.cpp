// The search: optimal within the discretization, on static maps (against
// an exhaustive Dijkstra) and among dynamic obstacles (against a
// uniform-cost search over time ticks), and its paths respect every
// reservation.
#include <cmath>

#include "mapfkc/planner/sipp.hpp"
#include "search_reference.hpp"
#include "test_support.hpp"
#include "world.hpp"

using namespace mapfkc;
using namespace mapfkc::planner;
using mapfkc::test::World;

namespace {

// Every cell a trajectory sweeps, at rest or moving, against the table.
void check_respects(const World& w, const Trajectory& tr) {
  auto check_cell = [&](int x, int y, double a, double b) {
    if (!(a < b) || !w.grid.in_bounds(x, y)) return;
    const int cell = w.grid.index({x, y});
    CHECK_FALSE(w.reservations.held(cell));
    for (const TimeInterval& r : w.reservations.reserved(cell)) {
      CAPTURE(x);
      CAPTURE(y);
      CAPTURE(a);
      CAPTURE(b);
      CAPTURE(r.begin);
      CAPTURE(r.end);
      CHECK_FALSE((a < r.end - 1e-9 && r.begin < b - 1e-9));
    }
  };
  double rest_since = 0.0;
  Cell at = tr.start;
  for (const TrajectoryMove& m : tr.moves) {
    const Transition& t = w.table.all()[static_cast<std::size_t>(m.transition)];
    if (t.from == 0) check_cell(at.x, at.y, rest_since, m.depart_s);
    check_cell(m.from.x, m.from.y, m.depart_s, m.depart_s + t.duration_s);
    at = {m.from.x + kDirX[m.dir], m.from.y + kDirY[m.dir]};
    check_cell(at.x, at.y, m.depart_s, m.depart_s + t.duration_s);
    rest_since = m.depart_s + t.duration_s;
  }
  check_cell(at.x, at.y, rest_since, 1e18);
}

// The tick world: a = d = 4, levels {0, 1, 2}: every move lasts a whole
// number of sixths of a second (t00 = 1 s, 0 -> 1 is 2 s, 1 -> 2 is 2/3 s,
// 2 -> 2 is 1/2 s), so the optimum lies on the tick grid and a search over
// ticks finds it exactly.
constexpr double kTick = 1.0 / 6.0;

// The same search: the same expansions, path, actions and times.
void check_same_search(const SearchResult& got, const SearchResult& expected) {
  REQUIRE(got.status == expected.status);
  CHECK(got.expansions == expected.expansions);
  REQUIRE(got.path.size() == expected.path.size());
  for (std::size_t k = 0; k < got.path.size(); ++k) {
    CHECK(got.path[k].state == expected.path[k].state);
    CHECK(got.path[k].action == expected.path[k].action);
    CHECK(got.path[k].arrival_s == expected.path[k].arrival_s);
    CHECK(got.path[k].departure_s == expected.path[k].departure_s);
  }
}

// The grid domain, counting the successors it returns; with `all`, it is
// told of no search, so that it leaves out nothing reached.
class CountingDomain final : public SearchDomain {
 public:
  CountingDomain(GridDomain& domain, bool all) : domain_(domain), all_(all) {}
  std::size_t state_count() const override { return domain_.state_count(); }
  bool start(SearchNode& out) const override { return domain_.start(out); }
  void successors(const SearchNode& node, const Sipp& search,
                  std::vector<SearchNode>& out) override {
    const std::size_t before = out.size();
    domain_.successors(node, all_ ? no_search_ : search, out);
    returned += out.size() - before;
  }
  double heuristic(const SearchNode& node) const override { return domain_.heuristic(node); }
  std::size_t likely_states(std::uint32_t state, std::span<std::uint32_t> out) const override {
    return domain_.likely_states(state, out);
  }
  bool is_goal(const SearchNode& node) const override { return domain_.is_goal(node); }

  std::size_t returned = 0;

 private:
  GridDomain& domain_;
  bool all_;
  const Sipp no_search_;
};

}  // namespace

TEST_CASE("on static maps the search finds the optimal single-agent cost (exhaustive Dijkstra)") {
  std::uint64_t rng = 7;
  struct Setup {
    SpeedTransitions table;
    double turn;
  };
  const std::vector<Setup> setups{{SpeedTransitions::kinematic(2, 1, 1, 0.5), 1.0},
                                  {SpeedTransitions::kinematic(3, 1.5, 1.5, 0.6), 0.5},
                                  {SpeedTransitions::kinematic(2, 1, 2, 0.4), 1.0},
                                  {SpeedTransitions::kinematic(0.5, 1, 1, 0.25), 2.0},
                                  {SpeedTransitions::fixed_speed(1.0), 1.0}};
  for (std::size_t s = 0; s < setups.size(); ++s) {
    for (Heuristic kind : {Heuristic::h1, Heuristic::h2, Heuristic::h3}) {
      for (int trial = 0; trial < 12; ++trial) {
        CAPTURE(s);
        CAPTURE(static_cast<int>(kind));
        CAPTURE(trial);
        World w(test::random_rows(9, 6, 20, rng), setups[s].table, setups[s].turn, kind);
        const Cell start{static_cast<int>(rng % 9), static_cast<int>((rng >> 8) % 6)};
        const Cell goal{static_cast<int>((rng >> 16) % 9), static_cast<int>((rng >> 24) % 6)};
        rng = rng * 31 + 17;
        if (!w.grid.passable(start) || !w.grid.passable(goal)) continue;
        const int dir = static_cast<int>((rng >> 5) % 4);
        const auto opt = test::optimal_cost_to_go(w.grid, w.free, w.table, w.turn_s, goal);
        const double best = opt[static_cast<std::size_t>(
            test::state_index(w.grid, w.grid.index(start), dir, 0, w.table.level_count()))];
        const SearchResult r = w.plan(start, dir, goal);
        if (std::isinf(best)) {
          CHECK(r.status == SearchStatus::no_path);
          continue;
        }
        REQUIRE(r.status == SearchStatus::found);
        CHECK(r.path.back().arrival_s == doctest::Approx(best).epsilon(1e-9));
        const Trajectory tr = w.domain.trajectory(r.path);
        CHECK(tr.arrival_s == doctest::Approx(best).epsilon(1e-9));
        CHECK(tr.goal() == goal);
      }
    }
  }
}

TEST_CASE(
    "among dynamic obstacles the search is optimal: same arrival as a uniform-cost search over "
    "time ticks") {
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 4, 4, 1);
  std::uint64_t rng = 11;
  int compared = 0;
  int delayed = 0;
  int later_when_weighted = 0;
  for (int trial = 0; trial < 150; ++trial) {
    CAPTURE(trial);
    World w(test::random_rows(6, 5, 15, rng), table, trial % 2 == 0 ? 1.0 : 0.5);
    auto next = [&rng](int n) {
      rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<int>((rng >> 33) % static_cast<std::uint64_t>(n));
    };
    const Cell start{next(6), next(5)};
    const Cell goal{next(6), next(5)};
    if (!w.grid.passable(start) || !w.grid.passable(goal) || start == goal) continue;
    const int dir = next(4);
    std::vector<test::TickReservation> reserved;
    for (int k = 0; k < 12; ++k) {
      const Cell c{next(6), next(5)};
      if (!w.grid.passable(c)) continue;
      const long begin = next(90);
      const long end = begin + 1 + next(30);
      if (c == start && begin <= 0) continue;
      reserved.push_back({w.grid.index(c), begin, end});
      w.reservations.reserve(w.grid.index(c), {begin * kTick, end * kTick});
    }
    const long reference =
        test::brute_force_arrival(w.grid, table, w.turn_s, kTick, reserved, start, dir, goal, 420);
    const SearchResult r = w.plan(start, dir, goal);
    if (reference < 0) {
      // Nothing within the horizon; the search may still find a later path.
      if (r.status == SearchStatus::found) CHECK(r.path.back().arrival_s > 420 * kTick - 1e-9);
      continue;
    }
    REQUIRE(r.status == SearchStatus::found);
    CHECK(r.path.back().arrival_s == doctest::Approx(reference * kTick).epsilon(1e-9));
    // Every time here is a multiple of the tick, so a resolution below it
    // drops no distinct arrival: still optimal.
    const SearchResult coarse = w.plan(start, dir, goal, 0.4 * kTick);
    REQUIRE(coarse.status == SearchStatus::found);
    CHECK(coarse.path.back().arrival_s == doctest::Approx(reference * kTick).epsilon(1e-9));
    check_respects(w, w.domain.trajectory(coarse.path));
    // Weighted A* (--suboptimality): feasible, never earlier than the
    // optimum, never later than W times it.
    for (double weight : {1.5, 3.0}) {
      const SearchResult weighted = w.plan(start, dir, goal, 0.0, weight);
      REQUIRE(weighted.status == SearchStatus::found);
      const double arrival = weighted.path.back().arrival_s;
      CHECK(arrival >= reference * kTick - 1e-9);
      CHECK(arrival <= weight * reference * kTick + 1e-9);
      if (arrival > reference * kTick + 1e-9) ++later_when_weighted;
      check_respects(w, w.domain.trajectory(weighted.path));
    }
    const Trajectory tr = w.domain.trajectory(r.path);
    check_respects(w, tr);
    ++compared;
    // Count the cases where the obstacles cost something (they matter).
    World empty(w.grid.rows(), table, w.turn_s);
    if (empty.plan(start, dir, goal).path.back().arrival_s < r.path.back().arrival_s - 1e-9)
      ++delayed;
  }
  CHECK(compared > 80);
  CHECK(delayed > 20);
  CHECK(later_when_weighted > 0);  // the weight changes what is found
}

TEST_CASE("a moving agent cannot wait: the optimum departs later and passes at full speed") {
  // A corridor; cell 4 is swept during (2, 4.5). Going flat out from t = 0
  // reaches it too early; the optimum waits 2.5 s at the start and passes
  // cell 3 at 2 m/s exactly at 4.5 s (7 s in all). Keeping only the earliest
  // arrival per safe interval of the moving states would stop in front of
  // the obstacle instead (7.5 s).
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 4, 4, 1);
  World w({"........"}, table, 1.0);
  w.reservations.reserve(w.grid.index({4, 0}), {2.0, 4.5});
  std::vector<test::TickReservation> reserved{{w.grid.index({4, 0}), 12, 27}};
  const long reference =
      test::brute_force_arrival(w.grid, table, 1.0, kTick, reserved, {0, 0}, 0, {7, 0}, 400);
  const SearchResult r = w.plan({0, 0}, 0, {7, 0});
  REQUIRE(r.status == SearchStatus::found);
  CHECK(r.path.back().arrival_s == doctest::Approx(reference * kTick));
  CHECK(r.path.back().arrival_s == doctest::Approx(7.0));
  check_respects(w, w.domain.trajectory(r.path));
}

TEST_CASE("no path: a start swept at time 0, a goal never free for good, a walled-in goal") {
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  {
    World w({"....."}, table, 1.0);
    w.reservations.reserve(w.grid.index({0, 0}), {-1, 2});
    CHECK(w.plan({0, 0}, 0, {4, 0}).status == SearchStatus::no_path);
  }
  {
    World w({"....."}, table, 1.0);
    w.reservations.reserve(w.grid.index({4, 0}), {10, kInfinity});
    CHECK(w.plan({0, 0}, 0, {4, 0}).status == SearchStatus::no_path);
  }
  {
    World w({"...@."}, table, 1.0);
    CHECK(w.plan({0, 0}, 0, {4, 0}).status == SearchStatus::no_path);
  }
  {
    World w({"....."}, table, 1.0);
    w.reservations.hold_endpoint(w.grid.index({2, 0}), +1);
    CHECK(w.plan({0, 0}, 0, {4, 0}).status == SearchStatus::no_path);
    const SearchResult home = w.plan({0, 0}, 0, {0, 0});
    REQUIRE(home.status == SearchStatus::found);
    CHECK(home.path.size() == 1);
    CHECK(home.path.back().arrival_s == 0.0);
  }
}

TEST_CASE("the deadline stops a search") {
  World w({"................................................"},
          SpeedTransitions::kinematic(2, 1, 1, 0.1), 1.0);
  for (int x = 0; x < 48; x += 3) w.reservations.reserve(x, {x * 0.3, x * 0.3 + 2});
  w.heuristic.set_goal(w.grid, w.free, {47, 0});
  w.domain.set_agent({0, 0}, 0, {47, 0}, w.heuristic);
  const SearchResult r =
      w.sipp.search(w.domain, {.deadline = Sipp::Clock::now() - std::chrono::seconds(1)});
  CHECK((r.status == SearchStatus::timed_out || r.expansions < 256));
}

TEST_CASE("one search object over domains of different sizes finds what a fresh one finds") {
  // The search keeps its per-state data between searches and grows it for
  // a larger domain: nothing of an earlier search may show in a later one.
  const SpeedTransitions table = SpeedTransitions::kinematic(2, 1, 1, 0.5);
  std::uint64_t rng = 5;
  World small(test::random_rows(7, 5, 15, rng), table, 1.0);
  World large(test::random_rows(40, 30, 20, rng), table, 1.0);
  for (int x = 0; x < 40; x += 4)
    large.reservations.reserve(large.grid.index({x, 3}), {x * 0.5, x * 0.5 + 3});
  Sipp shared;
  const auto search = [&](World& w, Sipp& sipp, Cell start, Cell goal) {
    w.heuristic.set_goal(w.grid, w.free, goal);
    w.domain.set_agent(start, 0, goal, w.heuristic);
    return sipp.search(w.domain);
  };
  for (int round = 0; round < 3; ++round) {
    for (World* w : {&small, &large, &small}) {
      const int width = w->grid.width();
      const int height = w->grid.height();
      for (int trial = 0; trial < 4; ++trial) {
        const Cell start{static_cast<int>(rng % width), static_cast<int>((rng >> 8) % height)};
        const Cell goal{static_cast<int>((rng >> 16) % width),
                        static_cast<int>((rng >> 24) % height)};
        rng = rng * 31 + 17;
        if (!w->grid.passable(start) || !w->grid.passable(goal)) continue;
        CAPTURE(round);
        CAPTURE(width);
        CAPTURE(trial);
        Sipp fresh;
        check_same_search(search(*w, shared, start, goal), search(*w, fresh, start, goal));
      }
    }
  }
}

TEST_CASE("stops the search has reached, left out of the successors, change nothing it finds") {
  // The domain skips a stop whose every arrival the search already holds
  // (Sipp::covers_rest); the same search with every successor returned
  // must expand the same nodes and find the same path, on crowded maps,
  // kinematic and at a fixed speed, exact and with an arrival resolution,
  // for a disk of one cell and one that sweeps its neighbours at rest.
  std::uint64_t rng = 29;
  std::size_t left_out = 0;
  int searches = 0;
  for (const SpeedTransitions& table :
       {SpeedTransitions::kinematic(2, 1, 1, 0.5), SpeedTransitions::fixed_speed(2)}) {
    for (int trial = 0; trial < 40; ++trial) {
      CAPTURE(trial);
      const double radius = trial % 3 == 2 ? 0.8 : 0.5;
      World w(test::random_rows(14, 10, 15, rng), table, trial % 2 == 0 ? 1.0 : 0.5, Heuristic::h2,
              radius);
      const auto next = [&rng](int n) {
        rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<int>((rng >> 33) % static_cast<std::uint64_t>(n));
      };
      const Cell start{next(14), next(10)};
      const Cell goal{next(14), next(10)};
      if (!w.grid.passable(start) || !w.grid.passable(goal) || start == goal) continue;
      for (int k = 0; k < 60; ++k) {
        const Cell c{next(14), next(10)};
        const double begin = next(400) * 0.1;
        if (!w.grid.passable(c) || (c == start && begin <= 0)) continue;
        w.reservations.reserve(w.grid.index(c), {begin, begin + 0.5 + next(50) * 0.1});
      }
      w.heuristic.set_goal(w.grid, w.free, goal);
      w.domain.set_agent(start, next(4), goal, w.heuristic);
      for (const double resolution : {0.0, 0.25}) {
        CountingDomain skipping(w.domain, false);
        CountingDomain all(w.domain, true);
        Sipp a;
        Sipp b;
        const SearchResult got = a.search(skipping, {std::nullopt, resolution});
        check_same_search(got, b.search(all, {std::nullopt, resolution}));
        if (got.status == SearchStatus::found) check_respects(w, w.domain.trajectory(got.path));
        CHECK(skipping.returned <= all.returned);
        left_out += all.returned - skipping.returned;
        ++searches;
      }
    }
  }
  CHECK(searches > 100);
  CHECK(left_out > 1000);  // the skip is taken, often
}
