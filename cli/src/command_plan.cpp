// `mapfkc plan`: prioritized SIPP-MAPFKC (or the fixed-speed baseline) on an
// instance; writes the plan and prints one summary line (formats.md, "Plan",
// "Exit codes": 0 all solved, 1 some agents unsolved, 2 bad input).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/instance.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/planner/planner.hpp"

namespace mapfkc::cli {
namespace {

struct PlanFlags {
  std::string instance;
  std::string out;
  double speed_step = 0.5;
  std::string heuristic = "h2";
  std::optional<double> fixed_speed;
  std::string order = "given";
  std::uint64_t seed = 1;
  double time_limit = 0.0;
  double arrival_resolution = planner::PlannerOptions{}.arrival_resolution_s;
  bool stats = false;
  bool sees_endpoints = false;
  double suboptimality = 1.0;
  ModelFlags model;
};

planner::PlannerOptions options_from(const PlanFlags& f) {
  planner::PlannerOptions o;
  o.speed_step = f.speed_step;
  o.heuristic = parse_heuristic(f.heuristic);
  o.fixed_speed = f.fixed_speed;
  o.order = f.order == "random" ? planner::Order::random : planner::Order::given;
  o.seed = f.seed;
  o.time_limit_s = f.time_limit;
  o.arrival_resolution_s = f.arrival_resolution;
  o.stats_in_plan = f.stats;
  o.heuristic_sees_endpoints = f.sees_endpoints;
  o.suboptimality = f.suboptimality;
  return o;
}

Instance load_instance(const PlanFlags& f) {
  ScenOptions scen;
  scen.model = f.model.apply(Model{});
  Instance instance = read_any_instance(f.instance, scen);
  instance.model = f.model.apply(instance.model);
  for (InstanceAgent& a : instance.agents) {
    if (a.model) a.model = f.model.apply(*a.model);
  }
  return instance;
}

// A progress line on a terminal, redrawn at most a few times a second and
// only once the run has taken a moment.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  ~ProgressLine() { clear(); }

  void update(const planner::Progress& p) {
    if (!enabled_ || p.elapsed_s < 0.5 || p.elapsed_s - last_s_ < 0.2) return;
    last_s_ = p.elapsed_s;
    std::fprintf(stderr, "\rplanning: %zu/%zu agents, %s s ", p.planned, p.total,
                 fixed_decimals(p.elapsed_s, 1).c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void clear() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  double last_s_ = 0.0;
};

std::string summary_line(const planner::PlanStats& s) {
  return "solved " + std::to_string(s.solved) + "/" + std::to_string(s.agents) +
         " agents, sum of costs " + fixed_decimals(s.sum_of_costs, 3) + " s, makespan " +
         fixed_decimals(s.makespan, 3) + " s, runtime " + fixed_decimals(s.runtime_s, 3) +
         " s, expansions " + std::to_string(s.expansions);
}

// Why the unsolved agents have no path: one line per reason (the agents
// in priority order), in the order of the reasons' first agents.
std::string reasons_text(const planner::PlanResult& result) {
  std::map<int, const planner::AgentOutcome*> by_id;
  for (const planner::AgentOutcome& o : result.outcomes) by_id[o.id] = &o;
  std::vector<std::pair<std::string, std::vector<int>>> lines;
  for (int id : result.unsolved_ids) {
    const std::string reason = planner::status_reason(*by_id.at(id));
    auto it = std::find_if(lines.begin(), lines.end(),
                           [&](const auto& line) { return line.first == reason; });
    if (it == lines.end()) it = lines.insert(lines.end(), {reason, {}});
    it->second.push_back(id);
  }
  std::ostringstream text;
  for (const auto& [reason, ids] : lines) {
    text << "  " << reason << ":";
    for (int id : ids) text << " " << id;
    text << "\n";
  }
  return text.str();
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<PlanFlags>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan collision-free trajectories that respect the agents' speed, acceleration and\n"
      "turning limits: prioritized SIPP-MAPFKC (Ali and Yakovlev, ICR 2021), or with\n"
      "--fixed-speed the classical baseline (one speed, instant starts and stops).\n"
      "Exit 0 all agents solved, 1 some unsolved (listed with why; each kept in the plan\n"
      "as one state at its start, in planner.without_path), 2 bad input.\n"
      "  mapfkc plan --instance I.json -o plan.json [--speed-step 0.5] [--heuristic h2]");
  cmd->add_option("--instance", flags->instance,
                  "The instance: a mapfkc.instance JSON, or a MovingAI .scen (headings east,\n"
                  "model from the model flags)")
      ->required();
  cmd->add_option("-o,--output", flags->out,
                  "Where to write the mapfkc.plan (atomically); without it the plan goes to\n"
                  "stdout and the summary to stderr");
  add_number_option(*cmd, "--speed-step", flags->speed_step,
                    "Speed discretization stp in m/s: the speed levels are 0, stp, 2 stp, ...\n"
                    "up to v_max (must be in (0, v_max])")
      ->capture_default_str();
  cmd->add_option("--heuristic", flags->heuristic,
                  "h1: time of each straight segment of a Manhattan path under the continuous\n"
                  "limits; h2: the same over the speed levels (usually the fastest); h3: reverse\n"
                  "Dijkstra on the static map at v_max")
      ->check(CLI::IsMember({"h1", "h2", "h3"}))
      ->capture_default_str();
  add_number_option(
      *cmd, "--fixed-speed", flags->fixed_speed,
      "The baseline: move at this speed (m/s, at most v_max) with instant starts and\n"
      "stops; the plan's a_max and d_max are null");
  cmd->add_option("--order", flags->order,
                  "Priority order: given (the instance's, first is highest) or random")
      ->check(CLI::IsMember({"given", "random"}))
      ->capture_default_str();
  add_number_option(*cmd, "--seed", flags->seed, "Seed of --order random")
      ->check(seed_number())
      ->capture_default_str();
  add_number_option(*cmd, "--time-limit", flags->time_limit,
                    "Seconds for the whole run; agents not planned by then are listed as\n"
                    "unsolved (timed out) and kept in the plan at their starts (0 = no limit)")
      ->check(non_negative_number())
      ->capture_default_str();
  add_arrival_resolution_option(*cmd, flags->arrival_resolution);
  cmd->add_flag("--heuristic-sees-endpoints", flags->sees_endpoints,
                "Not the paper's: the heuristic also routes around the starts and goals held\n"
                "for agents not planned yet and charges each detour's stops and turns (a\n"
                "reverse Dijkstra per agent). Each agent stays optimal; the search takes\n"
                "other nodes first, so plans differ (recorded in the plan's \"planner\")");
  add_number_option(
      *cmd, "--suboptimality", flags->suboptimality,
      "Not the paper's: W >= 1 runs each agent's search as weighted A* (f = g + W h);\n"
      "each agent arrives at most W times as late as it could against the agents\n"
      "planned before it, in far fewer expansions (1 = the paper's optimal search;\n"
      "recorded in the plan's \"planner\"). For large fleets W = 3 plans about ten\n"
      "times faster for 6 % more sum of costs, W = 5 twenty times for 18 % (1000\n"
      "agents on Map3; docs/performance.md)")
      ->check(number_in(1.0, planner::kMaxSuboptimality))
      ->capture_default_str();
  cmd->add_flag("--stats", flags->stats,
                "Also record runtime, expansions and the count of agents of each status\n"
                "(solved, no_path, ...) in the plan's \"planner\" field (the plan's bytes then\n"
                "depend on the machine)");
  flags->model.add_to(*cmd);
  cmd->footer(
      "Model flags override the instance's model (and every agent's own). Defaults of a\n"
      ".scen: v_max 2 m/s, a_max = d_max = 1 m/s^2, radius 0.5 m, turn_time 1 s.");
  cmd->callback([flags, &exit_code] {
    const Instance instance = load_instance(*flags);
    if (!flags->out.empty()) check_output_path(flags->out);  // before a long search, not after
    planner::PlannerOptions options = options_from(*flags);
    ProgressLine progress(stderr_is_terminal());
    options.on_progress = [&progress](const planner::Progress& p) { progress.update(p); };
    const planner::PlanResult result = planner::plan_instance(instance, options);
    progress.clear();
    std::ostream& report = flags->out.empty() ? std::cerr : std::cout;
    if (flags->out.empty()) {
      std::cout << format_plan(result.plan, std::filesystem::current_path() / "plan.json");
    } else {
      write_plan(result.plan, flags->out);
    }
    report << summary_line(result.stats) << "\n";
    if (!result.unsolved_ids.empty()) {
      report << "unsolved agents:";
      for (int id : result.unsolved_ids) report << " " << id;
      report << "\n";
      report << reasons_text(result);
    }
    exit_code = result.unsolved_ids.empty() ? 0 : 1;
  });
}

}  // namespace mapfkc::cli
