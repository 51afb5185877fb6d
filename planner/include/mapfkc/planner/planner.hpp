// Prioritized SIPP-MAPFKC (Algorithm 1 of the paper): agents planned one by
// one in priority order, each by SIPP over (cell, heading, speed level, safe
// interval) against the reservations of those planned before; and the
// fixed-speed baseline of the evaluation through the same search.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::planner {

/// Section 4.1: H1 continuous straight runs, H2 runs over the speed levels,
/// H3 reverse Dijkstra on the static map.
enum class Heuristic { h1, h2, h3 };
enum class Order { given, random };

struct Progress {
  std::size_t planned = 0;  // agents done (solved or not)
  std::size_t total = 0;
  double elapsed_s = 0;
};

struct PlannerOptions {
  double speed_step = 0.5;  // m/s, stp of V = {0, stp, ..., floor(v_max/stp) stp}
  Heuristic heuristic = Heuristic::h2;
  std::optional<double> fixed_speed;  // the baseline: speed set {V}, unlimited acceleration
  Order order = Order::given;
  std::uint64_t seed = 1;   // for Order::random
  double time_limit_s = 0;  // 0 = none; bounds the whole run
  // s; arrivals at a moving state this close to one already reached are
  // dropped (0: exact). Bounds the otherwise combinatorial number of
  // distinct arrival times at fine speed steps; see Sipp::search.
  double arrival_resolution_s = 0.01;
  bool stats_in_plan =
      false;  // timings into plan.planner (else the bytes depend only on the input)
  std::function<void(const Progress&)> on_progress;  // after each agent
};

struct PlanStats {
  std::size_t agents = 0, solved = 0;
  double sum_of_costs = 0;  // s, sum of arrival times at the goals of solved agents
  double makespan = 0;      // s, the latest of them
  double runtime_s = 0;
  std::uint64_t expansions = 0;
};

struct PlanResult {
  Plan plan;                      // the solved agents, in instance order
  std::vector<int> unsolved_ids;  // in priority order
  PlanStats stats;
};

/// Plans every agent of the instance. InputError on bad options (speed step
/// not in (0, v_max], fixed speed not in (0, v_max], negative time limit or
/// arrival resolution, no a_max/d_max for the kinematic planner) or a bad
/// instance.
PlanResult plan_instance(const Instance& instance, const PlannerOptions& options);

/// "h1", "h2", "h3".
const char* heuristic_name(Heuristic heuristic);

}  // namespace mapfkc::planner
