// Prioritized SIPP-MAPFKC (Algorithm 1 of the paper): agents planned one by
// one in priority order, each by SIPP over (cell, heading, speed level, safe
// interval) against the reservations of those planned before; and the
// fixed-speed baseline of the evaluation through the same search.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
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

/// The largest PlannerOptions::suboptimality: beyond it the bound says nothing.
inline constexpr double kMaxSuboptimality = 100.0;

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
  // Not the paper's: the heuristic also routes around the endpoints held for
  // agents not planned yet (see GoalHeuristic). Still optimal per agent;
  // among equal-cost paths it may pick another, so plans can differ.
  bool heuristic_sees_endpoints = false;
  // Not the paper's: weighted A* (f = g + W h) for each agent, W >= 1; each
  // agent's arrival is at most W times its earliest against the
  // reservations. 1 is the paper's optimal search.
  double suboptimality = 1.0;
  bool stats_in_plan =
      false;  // timings into plan.planner (else the bytes depend only on the input)
  std::function<void(const Progress&)> on_progress;  // after each agent
};

/// The model limits the planner accepts (InputError outside them). Inside,
/// its plans hold to the validator's absolute tolerance of 1e-6; far
/// outside (a_max 1e5, turn_time 1e300, a_max 1e-300) the written times and
/// positions lose the precision to. The acceleration and deceleration of
/// a rest-to-rest move must each last phase_min (m and s): a_max 1e2 with
/// d_max 1e-3 would accelerate over a micrometre.
struct ModelLimits {
  double speed_min = 1e-3, speed_max = 1e3;                // m/s: v_max, fixed_speed
  double acceleration_min = 1e-3, acceleration_max = 1e2;  // m/s^2: a_max, d_max
  double turn_time_max_s = 1e3;                            // per 90 degrees
  double radius_max_m = 100.0;
  double phase_min = 1e-4;  // m and s
};

struct PlanStats {
  std::size_t agents = 0, solved = 0;
  double sum_of_costs = 0;  // s, sum of arrival times at the goals of solved agents
  double makespan = 0;      // s, the latest of them
  double runtime_s = 0;
  std::uint64_t expansions = 0;
};

/// What became of one agent: solved, or why it has no path. Before its
/// search: its start, then its goal, must fit the map at its radius, and
/// the goal must be connected to the start in the free space of the
/// static map. A search that ends without a path is put down to an
/// overlapping start or goal where there is one, else to the other agents.
enum class AgentStatus {
  solved,
  start_does_not_fit,  // its disk at rest on the start overlaps a blocked cell or the map's edge
  goal_does_not_fit,   // the same at the goal
  goal_unreachable,    // the static map walls the goal off from the start at its radius
  overlaps_endpoint,   // its start or goal disk overlaps another agent's start or goal disk
  no_path,             // no path around the agents planned before it and the starts and
                       // goals of those not planned yet
  timed_out,           // the time limit ran out, in its search or before it
};

/// One agent's outcome.
struct AgentOutcome {
  int id = 0;
  AgentStatus status = AgentStatus::solved;
  int other_id = -1;  // overlaps_endpoint: the agent whose start or goal it overlaps
};

struct PlanResult {
  /// Every agent, in instance order; one without a path is one state at
  /// its start, its id listed in plan.planner["without_path"], so that
  /// validating the plan reports its goal unreached.
  Plan plan;
  std::vector<AgentOutcome> outcomes;  // in instance order
  std::vector<int> unsolved_ids;       // in priority order
  PlanStats stats;
};

/// Plans every agent of the instance. InputError, before any work, on bad
/// options (speed step not in (0, v_max], fixed speed not in
/// [speed_min, v_max], negative time limit or arrival resolution,
/// suboptimality not in [1, kMaxSuboptimality], no
/// a_max/d_max for the kinematic planner, a model outside ModelLimits, more
/// speed levels or transitions than kMaxSpeedLevels / kMaxTransitions, or
/// more than 2^31 search states) or a bad instance. A time limit bounds the
/// whole run, building the per-model tables included; one too large for the
/// clock is no limit.
PlanResult plan_instance(const Instance& instance, const PlannerOptions& options);

/// "h1", "h2", "h3".
const char* heuristic_name(Heuristic heuristic);

/// "solved", "start_does_not_fit", "goal_does_not_fit", "goal_unreachable",
/// "overlaps_endpoint", "no_path", "timed_out": the plan's and --stats' words.
const char* status_name(AgentStatus status);

/// One line for the terminal, e.g. "its goal disk overlaps the start or
/// goal of agent 4".
std::string status_reason(const AgentOutcome& outcome);

}  // namespace mapfkc::planner
