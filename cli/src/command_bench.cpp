// `mapfkc bench`: the paper's experiment as a grid of runs, written as CSV
// and plotted like the paper's Fig. 3.
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "bench_plot.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "draw_module.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/bench/bench_csv.hpp"
#include "mapfkc/bench/bench_runner.hpp"
#include "mapfkc/bench/parallel_runs.hpp"
#include "mapfkc/format/number_text.hpp"

namespace mapfkc::cli {
namespace {

struct BenchFlags {
  std::vector<std::string> maps;
  std::vector<int> agents;
  int instances = 1;
  std::uint64_t seed = 1;
  std::vector<double> speed_steps{0.1, 0.25, 0.4, 0.5, 0.66, 1.0};
  std::vector<std::string> heuristics{"h1", "h2", "h3"};
  std::vector<double> fixed_speeds{1.0, 2.0};
  std::vector<double> execute_speeds;
  ModelFlags model;
  double time_limit_s = 0;
  double arrival_resolution_s = planner::PlannerOptions{}.arrival_resolution_s;
  int jobs = 0;  // 0: every core this process may use
  std::string shard = "1/1";
  std::vector<std::string> merge;
  std::string csv;
  std::string plot;
};

std::string clock_text(double seconds) {
  const long s = std::lround(seconds);
  std::ostringstream out;
  out << s / 60 << ':' << std::setw(2) << std::setfill('0') << s % 60;
  return out.str();
}

void show_progress(const bench::BenchProgress& p) {
  const double left = p.done == 0 ? 0.0
                                  : p.elapsed_s / static_cast<double>(p.done) *
                                        static_cast<double>(p.total - p.done);
  std::cerr << "\r[" << p.done << "/" << p.total << "] " << clock_text(p.elapsed_s) << " elapsed, ~"
            << clock_text(left) << " left";
  if (p.last) {
    std::cerr << "  " << p.last->map << " #" << p.last->instance << " "
              << bench::bench_run_label(*p.last) << "   ";
  }
  if (p.done == p.total) std::cerr << "\n";
  std::cerr.flush();
}

bench::BenchConfig grid_config(const BenchFlags& f) {
  if (f.maps.empty()) throw InputError("--map", "", "give at least one .map file (or --merge)");
  if (f.agents.empty()) throw InputError("--agents", "", "give the agents per instance");
  bench::BenchConfig config;
  for (const std::string& m : f.maps) config.maps.emplace_back(m);
  config.agents = f.agents;
  config.instances = f.instances;
  config.seed = f.seed;
  config.speed_steps = f.speed_steps;
  for (const std::string& h : f.heuristics)
    config.heuristics.push_back(parse_heuristic(h, "--heuristics"));
  config.fixed_speeds = f.fixed_speeds;
  config.execute_speeds = f.execute_speeds;
  config.model = f.model.apply(Model{});
  config.time_limit_s = f.time_limit_s;
  config.arrival_resolution_s = f.arrival_resolution_s;
  config.shard = bench::parse_shard(f.shard);
  config.jobs = f.jobs > 0 ? f.jobs : bench::available_cores();
  for (double step : config.speed_steps) {
    if (!(step > 0.0) || step > config.model.v_max) {
      throw InputError("--speed-steps", "",
                       "a speed step must be in (0, v_max], found " + std::to_string(step));
    }
  }
  for (double v : config.fixed_speeds) {
    if (!(v > 0.0) || v > config.model.v_max) {
      throw InputError("--fixed-speeds", "",
                       "a fixed speed must be in (0, v_max], found " + std::to_string(v));
    }
  }
  for (double v : config.execute_speeds) {
    if (!(v > 0.0) || v > config.model.v_max) {
      throw InputError("--execute-speeds", "",
                       "a fixed speed must be in (0, v_max], found " + std::to_string(v));
    }
  }
  return config;
}

// Outputs are written at the end: refuse a bad path before hours of runs.
void check_outputs(const BenchFlags& f) {
  if (!f.csv.empty()) check_output_path(f.csv);
  if (!f.plot.empty()) {
    check_output_path(f.plot);
    require_drawing_module();
  }
  if (!f.csv.empty() && !f.plot.empty() && same_file(f.csv, f.plot))
    throw InputError(f.plot, "", "--csv and --plot name the same file; give two");
}

// Writes the CSV and the plot, prints the one-line summary; the counts of
// unsolved and infeasible runs decide the exit code.
bool write_outputs(const std::vector<bench::BenchRow>& rows, const bench::BenchConfig& config,
                   const BenchFlags& f) {
  std::size_t solved = 0;
  std::size_t invalid = 0;
  double runtime = 0;
  for (const bench::BenchRow& r : rows) {
    solved += r.solved ? 1 : 0;
    runtime += r.runtime_s;
    if (!r.valid) {
      ++invalid;
      std::cerr << "mapfkc bench: error: infeasible plan: " << r.map << " instance " << r.instance
                << " seed " << r.seed << " " << bench::bench_run_label(r) << ": " << r.violations
                << " violations\n";
    }
  }
  if (!f.csv.empty()) write_text_file_atomic(f.csv, bench::format_bench_csv(rows));
  if (!f.plot.empty()) write_bench_plot(rows, config, f.plot);
  std::cout << rows.size() << " runs: " << solved << " solved, " << invalid
            << " infeasible, planner time " << fixed_decimals(runtime, 2) << " s";
  if (!f.csv.empty()) std::cout << ", csv " << f.csv;
  if (!f.plot.empty()) std::cout << ", plot " << f.plot;
  std::cout << "\n";
  return invalid == 0 && solved == rows.size();
}

int run_grid(const BenchFlags& f) {
  const bench::BenchConfig config = grid_config(f);
  check_outputs(f);
  const bool terminal = stderr_is_terminal();
  if (terminal) {
    const auto [first, last] = bench::shard_range(bench::bench_run_count(config), config.shard);
    std::cerr << "mapfkc bench: runs " << first + 1 << "-" << last << " of "
              << bench::bench_run_count(config) << " (shard " << f.shard << "), " << config.jobs
              << " at a time\n";
  }
  const std::vector<bench::BenchRow> rows = bench::run_bench(
      config, terminal ? show_progress : std::function<void(const bench::BenchProgress&)>{});
  return write_outputs(rows, config, f) ? 0 : 1;
}

// --merge: the shards' CSVs, in the order given, as one; exit 0 once read
// and written (the rows' own verdicts are in the summary line).
int run_merge(const BenchFlags& f) {
  check_outputs(f);
  const std::vector<bench::BenchRow> rows = bench::merge_bench_csvs(f.merge);
  bench::BenchConfig titles;  // the plot's titles name the model only
  titles.model = f.model.apply(Model{});
  write_outputs(rows, titles, f);
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<BenchFlags>();
  CLI::App* cmd = app.add_subcommand("bench",
                                     "Run the paper's experiment: heuristics x speed steps, "
                                     "fixed-speed baselines and executed fixed-speed plans, as "
                                     "CSV and plots");
  CLI::Option* map = cmd->add_option("--map", f->maps, "A .map file (repeat for several)");
  add_number_option(*cmd, "--agents", f->agents,
                    "Agents per instance: one number, or one per --map (comma-separated)")
      ->delimiter(',');
  add_number_option(*cmd, "--instances", f->instances,
                    "Instances per map (seeds seed, seed+1, ...), at most 10000")
      ->check(whole_number_in(1, 10000))
      ->capture_default_str();
  add_number_option(*cmd, "--seed", f->seed, "First instance seed")
      ->check(seed_number())
      ->capture_default_str();
  add_number_option(*cmd, "--speed-steps", f->speed_steps,
                    "Speed steps for SIPP-MAPFKC, m/s (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--heuristics", f->heuristics, "Heuristics: h1,h2,h3")
      ->delimiter(',')
      ->capture_default_str();
  add_number_option(*cmd, "--fixed-speeds", f->fixed_speeds,
                    "Speeds for the fixed-speed baseline, m/s (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  add_number_option(*cmd, "--execute-speeds", f->execute_speeds,
                    "Method execute: plan at each of these fixed speeds (m/s, comma-separated),\n"
                    "then drive the plan with the model's limits (mapfkc execute); runtime is\n"
                    "planning plus execution, costs are the executed plan's (default: none)")
      ->delimiter(',');
  f->model.add_to(*cmd);
  add_number_option(*cmd, "--time-limit", f->time_limit_s, "Seconds per run (0: none)")
      ->check(non_negative_number());
  add_arrival_resolution_option(*cmd, f->arrival_resolution_s);
  add_number_option(*cmd, "-j,--jobs", f->jobs,
                    "Runs at a time, one thread each (default: the cores this process may use)")
      ->check(whole_number_in(1, 1024));
  cmd->add_option("--shard", f->shard,
                  "Run only the K-th of N contiguous slices of the grid (K from 1); the shards' "
                  "CSVs in order K = 1..N are the grid's")
      ->capture_default_str();
  cmd->add_option("--merge", f->merge,
                  "Read these bench CSVs (e.g. one per shard) in order instead of running; "
                  "with --csv and --plot, write them as one")
      ->excludes(map);
  cmd->add_option("--csv", f->csv, "Write one row per run to this CSV file");
  cmd->add_option("--plot", f->plot, "Write the runtime and cost plots to this PNG file");
  cmd->footer(
      "Exit code 1 if any run is unsolved or its plan infeasible (--merge: 0 once the CSVs are\n"
      "read and written). Model defaults: the paper's first setting (v_max 2, a_max = d_max = 1,\n"
      "radius 0.5, turn_time 1); with --merge they only title the plot.");
  cmd->callback([f, &exit_code] { exit_code = f->merge.empty() ? run_grid(*f) : run_merge(*f); });
}

}  // namespace mapfkc::cli
