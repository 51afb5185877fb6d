#include "mapfkc/planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "mapfkc/format/input_error.hpp"
#include "mapfkc/format/random.hpp"
#include "mapfkc/planner/direction.hpp"
#include "mapfkc/planner/free_space.hpp"
#include "mapfkc/planner/goal_heuristic.hpp"
#include "mapfkc/planner/grid_domain.hpp"
#include "mapfkc/planner/reservation_table.hpp"
#include "mapfkc/planner/sipp.hpp"
#include "mapfkc/planner/speed_transitions.hpp"
#include "mapfkc/planner/straight_run_costs.hpp"
#include "mapfkc/planner/sweep.hpp"
#include "mapfkc/planner/trajectory.hpp"
#include "number_text.hpp"

namespace mapfkc::planner {
namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void bad_option(const std::string& name, const std::string& message) {
  throw InputError("planner options", name, message);
}

SpeedTransitions table_for(const Model& model, const PlannerOptions& options) {
  if (options.fixed_speed) {
    const double v = *options.fixed_speed;
    if (!(v > 0.0) || !std::isfinite(v)) bad_option("fixed_speed", "must be a positive number");
    if (v > model.v_max * (1.0 + 1e-12)) {
      bad_option("fixed_speed", "must not exceed v_max (" + number_text(model.v_max) + "), found " +
                                    number_text(v));
    }
    return SpeedTransitions::fixed_speed(v);
  }
  if (!model.a_max || !model.d_max) {
    bad_option(
        "model",
        "the kinematic planner needs a_max and d_max (null means unlimited; use a fixed speed)");
  }
  return SpeedTransitions::kinematic(model.v_max, *model.a_max, *model.d_max, options.speed_step);
}

// Everything that depends on an agent's model, built once per distinct model.
struct ModelContext {
  ModelContext(const Model& m, const Grid& grid, const PlannerOptions& options, double reach_m,
               const ReservationTable& reservations)
      : model(m),
        table(table_for(m, options)),
        sweeps(table, reach_m),
        free_space(grid, m.radius_m),
        runs(options.heuristic == Heuristic::h3
                 ? nullptr
                 : std::make_unique<StraightRunCosts>(table,
                                                      options.heuristic == Heuristic::h1
                                                          ? StraightRunCosts::Kind::continuous
                                                          : StraightRunCosts::Kind::discrete,
                                                      std::max(grid.width(), grid.height()) + 1)),
        heuristic(options.heuristic, runs.get(), table.top_speed(), m.turn_time_s),
        domain(grid, free_space, table, sweeps, reservations, m.turn_time_s) {}

  Model model;
  SpeedTransitions table;
  TransitionSweeps sweeps;
  FreeSpace free_space;
  std::unique_ptr<StraightRunCosts> runs;
  GoalHeuristic heuristic;
  GridDomain domain;
};

void check_model(const Model& m) {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(m.radius_m)) bad_option("model/radius", "must be a positive number");
  if (!positive(m.v_max)) bad_option("model/v_max", "must be a positive number");
  if (!(m.turn_time_s >= 0.0) || !std::isfinite(m.turn_time_s)) {
    bad_option("model/turn_time", "must be a non-negative number");
  }
}

std::vector<std::size_t> priority_order(std::size_t n, const PlannerOptions& options) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (options.order == Order::random) {
    SplitMix64 random(options.seed);
    for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[random.below(i)]);
  }
  return order;
}

Json planner_metadata(const PlannerOptions& options) {
  Json meta = Json::object();
  if (options.fixed_speed) {
    meta["algorithm"] = "sipp-fixed-speed";
    meta["fixed_speed"] = *options.fixed_speed;
  } else {
    meta["algorithm"] = "sipp-mapfkc";
    meta["speed_step"] = options.speed_step;
  }
  meta["heuristic"] = heuristic_name(options.heuristic);
  if (options.order == Order::random) {
    meta["order"] = "random";
    meta["seed"] = options.seed;
  }
  return meta;
}

Model plan_model(Model m, const PlannerOptions& options) {
  if (options.fixed_speed) m.a_max = m.d_max = std::nullopt;
  return m;
}

}  // namespace

const char* heuristic_name(Heuristic heuristic) {
  switch (heuristic) {
    case Heuristic::h1:
      return "h1";
    case Heuristic::h3:
      return "h3";
    default:
      return "h2";
  }
}

PlanResult plan_instance(const Instance& instance, const PlannerOptions& options) {
  const auto started = Clock::now();
  if (!(options.time_limit_s >= 0.0) || std::isnan(options.time_limit_s)) {
    bad_option("time_limit_s", "must be zero (none) or positive");
  }
  const Grid& grid = instance.map.grid;
  check_instance_agents(instance, "instance");

  // One sweep distance for all: 2 x the largest radius keeps the collision
  // argument valid for agents of different sizes.
  double radius = instance.model.radius_m;
  check_model(instance.model);
  for (const InstanceAgent& a : instance.agents) {
    if (a.model) {
      check_model(*a.model);
      radius = std::max(radius, a.model->radius_m);
    }
  }
  ReservationTable reservations(grid.width(), grid.height(), 2.0 * radius);
  std::vector<std::unique_ptr<ModelContext>> contexts;
  auto context_of = [&](const Model& m) -> ModelContext& {
    for (auto& c : contexts) {
      if (c->model == m) return *c;
    }
    contexts.push_back(
        std::make_unique<ModelContext>(m, grid, options, 2.0 * radius, reservations));
    return *contexts.back();
  };
  context_of(instance.model);  // option errors surface even without agents
  for (const InstanceAgent& a : instance.agents) context_of(instance.model_of(a));

  PlanResult result;
  result.plan.map = instance.map;
  result.plan.model = plan_model(instance.model, options);
  result.plan.planner = planner_metadata(options);
  result.stats.agents = instance.agents.size();

  // Every start and goal is reserved for all time until its agent is planned.
  for (const InstanceAgent& a : instance.agents) {
    reservations.hold_endpoint(grid.index(a.start), +1);
    reservations.hold_endpoint(grid.index(a.goal), +1);
  }
  std::optional<Clock::time_point> deadline;
  if (options.time_limit_s > 0.0) {
    deadline = started + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(options.time_limit_s));
  }

  Sipp sipp;
  std::vector<std::optional<PlanAgent>> planned(instance.agents.size());
  const std::vector<std::size_t> order = priority_order(instance.agents.size(), options);
  bool out_of_time = false;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const InstanceAgent& agent = instance.agents[order[k]];
    out_of_time = out_of_time || (deadline && Clock::now() > *deadline);
    bool solved = false;
    if (!out_of_time) {
      ModelContext& ctx = context_of(instance.model_of(agent));
      reservations.hold_endpoint(grid.index(agent.start), -1);
      reservations.hold_endpoint(grid.index(agent.goal), -1);
      ctx.heuristic.set_goal(grid, ctx.free_space, agent.goal);
      const int start_dir = direction_of_degrees(agent.heading_deg);
      ctx.domain.set_agent(agent.start, start_dir < 0 ? 0 : start_dir, agent.goal, ctx.heuristic);
      SearchResult found = sipp.search(ctx.domain, deadline);
      result.stats.expansions += found.expansions;
      if (found.status == SearchStatus::found) {
        const Trajectory trajectory = ctx.domain.trajectory(found.path);
        reserve_trajectory(trajectory, ctx.table, ctx.sweeps, reservations);
        PlanAgent out;
        out.id = agent.id;
        out.start = Point{double(agent.start.x), double(agent.start.y)};
        out.goal = Point{double(agent.goal.x), double(agent.goal.y)};
        if (agent.model) out.model = plan_model(*agent.model, options);
        out.states = trajectory_states(trajectory, ctx.table, ctx.model.turn_time_s);
        planned[order[k]] = std::move(out);
        result.stats.sum_of_costs += trajectory.arrival_s;
        result.stats.makespan = std::max(result.stats.makespan, trajectory.arrival_s);
        ++result.stats.solved;
        solved = true;
      } else {
        out_of_time = found.status == SearchStatus::timed_out;
        // Unplanned: its endpoints stay reserved, as for any agent not yet planned.
        reservations.hold_endpoint(grid.index(agent.start), +1);
        reservations.hold_endpoint(grid.index(agent.goal), +1);
      }
    }
    if (!solved) result.unsolved_ids.push_back(agent.id);
    if (options.on_progress) {
      options.on_progress(Progress{k + 1, order.size(),
                                   std::chrono::duration<double>(Clock::now() - started).count()});
    }
  }
  for (auto& a : planned) {
    if (a) result.plan.agents.push_back(std::move(*a));
  }
  result.stats.runtime_s = std::chrono::duration<double>(Clock::now() - started).count();
  if (options.stats_in_plan) {
    result.plan.planner["runtime_s"] = result.stats.runtime_s;
    result.plan.planner["expansions"] = result.stats.expansions;
    result.plan.planner["solved"] = result.stats.solved;
    result.plan.planner["agents"] = result.stats.agents;
  }
  return result;
}

}  // namespace mapfkc::planner
