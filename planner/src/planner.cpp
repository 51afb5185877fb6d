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
  if (!options.fixed_speed) meta["arrival_resolution"] = options.arrival_resolution_s;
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

namespace {

// One run of Algorithm 1's Plan(): the reservation table, what depends on
// each model, and the search buffers, for one instance.
class PrioritizedRun {
 public:
  PrioritizedRun(const Instance& instance, const PlannerOptions& options)
      : instance_(instance),
        options_(options),
        grid_(instance.map.grid),
        started_(Clock::now()),
        reach_m_(2.0 * largest_radius(instance)),
        reservations_(grid_.width(), grid_.height(), reach_m_) {
    if (options.time_limit_s > 0.0) {
      deadline_ = started_ + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(options.time_limit_s));
    }
    context_of(instance.model);  // option errors surface even without agents
    for (const InstanceAgent& a : instance.agents) context_of(instance.model_of(a));
  }

  PlanResult run() {
    PlanResult result;
    result.plan.map = instance_.map;
    result.plan.model = plan_model(instance_.model, options_);
    result.plan.planner = planner_metadata(options_);
    result.stats.agents = instance_.agents.size();
    // Every start and goal is reserved for all time until its agent is planned.
    for (const InstanceAgent& a : instance_.agents) hold_endpoints(a, +1);

    std::vector<std::optional<PlanAgent>> planned(instance_.agents.size());
    const std::vector<std::size_t> order = priority_order(instance_.agents.size(), options_);
    bool out_of_time = false;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const InstanceAgent& agent = instance_.agents[order[k]];
      out_of_time = out_of_time || (deadline_ && Clock::now() > *deadline_);
      if (!out_of_time) {
        const SearchStatus status = plan_agent(agent, planned[order[k]], result.stats);
        out_of_time = status == SearchStatus::timed_out;
      }
      if (!planned[order[k]]) result.unsolved_ids.push_back(agent.id);
      if (options_.on_progress) options_.on_progress(Progress{k + 1, order.size(), elapsed_s()});
    }
    for (auto& a : planned) {
      if (a) result.plan.agents.push_back(std::move(*a));
    }
    result.stats.runtime_s = elapsed_s();
    if (options_.stats_in_plan) {
      result.plan.planner["runtime_s"] = result.stats.runtime_s;
      result.plan.planner["expansions"] = result.stats.expansions;
      result.plan.planner["solved"] = result.stats.solved;
      result.plan.planner["agents"] = result.stats.agents;
    }
    return result;
  }

 private:
  // One sweep distance for all: 2 x the largest radius keeps the collision
  // argument valid for agents of different sizes.
  static double largest_radius(const Instance& instance) {
    double radius = instance.model.radius_m;
    check_model(instance.model);
    for (const InstanceAgent& a : instance.agents) {
      if (!a.model) continue;
      check_model(*a.model);
      radius = std::max(radius, a.model->radius_m);
    }
    return radius;
  }

  ModelContext& context_of(const Model& m) {
    for (auto& c : contexts_) {
      if (c->model == m) return *c;
    }
    contexts_.push_back(
        std::make_unique<ModelContext>(m, grid_, options_, reach_m_, reservations_));
    return *contexts_.back();
  }

  void hold_endpoints(const InstanceAgent& a, int delta) {
    reservations_.hold_endpoint(grid_.index(a.start), delta);
    reservations_.hold_endpoint(grid_.index(a.goal), delta);
  }

  // SIPP for one agent against the reservations (its own endpoints
  // released); when solved, its trajectory's sweep replaces them.
  SearchStatus plan_agent(const InstanceAgent& agent, std::optional<PlanAgent>& out,
                          PlanStats& stats) {
    ModelContext& ctx = context_of(instance_.model_of(agent));
    hold_endpoints(agent, -1);
    ctx.heuristic.set_goal(grid_, ctx.free_space, agent.goal);
    const int start_dir = direction_of_degrees(agent.heading_deg);
    ctx.domain.set_agent(agent.start, start_dir < 0 ? 0 : start_dir, agent.goal, ctx.heuristic);
    const SearchResult found = sipp_.search(ctx.domain, deadline_, options_.arrival_resolution_s);
    stats.expansions += found.expansions;
    if (found.status != SearchStatus::found) {
      hold_endpoints(agent, +1);  // unplanned: reserved as for any agent not planned yet
      return found.status;
    }
    const Trajectory trajectory = ctx.domain.trajectory(found.path);
    reserve_trajectory(trajectory, ctx.table, ctx.sweeps, reservations_);
    PlanAgent& a = out.emplace();
    a.id = agent.id;
    a.start = Point{double(agent.start.x), double(agent.start.y)};
    a.goal = Point{double(agent.goal.x), double(agent.goal.y)};
    if (agent.model) a.model = plan_model(*agent.model, options_);
    a.states = trajectory_states(trajectory, ctx.table, ctx.model.turn_time_s);
    stats.sum_of_costs += trajectory.arrival_s;
    stats.makespan = std::max(stats.makespan, trajectory.arrival_s);
    ++stats.solved;
    return found.status;
  }

  double elapsed_s() const {
    return std::chrono::duration<double>(Clock::now() - started_).count();
  }

  const Instance& instance_;
  const PlannerOptions& options_;
  const Grid& grid_;
  Clock::time_point started_;
  std::optional<Clock::time_point> deadline_;
  double reach_m_;
  ReservationTable reservations_;
  std::vector<std::unique_ptr<ModelContext>> contexts_;
  Sipp sipp_;
};

}  // namespace

PlanResult plan_instance(const Instance& instance, const PlannerOptions& options) {
  if (!(options.time_limit_s >= 0.0) || std::isnan(options.time_limit_s)) {
    bad_option("time_limit_s", "must be zero (none) or positive");
  }
  if (!(options.arrival_resolution_s >= 0.0) || !std::isfinite(options.arrival_resolution_s)) {
    bad_option("arrival_resolution_s", "must be zero (exact) or positive");
  }
  check_instance_agents(instance, "instance");
  return PrioritizedRun(instance, options).run();
}

}  // namespace mapfkc::planner
