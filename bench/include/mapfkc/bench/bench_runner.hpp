// The benchmark grid of the paper's experiment (Section 5): for each map and
// seeded instance, every heuristic x speed step with SIPP-MAPFKC and every
// fixed speed with the baseline, and each fixed-speed plan of
// execute_speeds driven by the kinematic model (execute/executor.hpp);
// every plan validated. The grid's runs have
// a fixed order; a shard is a contiguous slice of it and the runs of a shard
// may run on several threads, the rows staying in grid order.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mapfkc/format/model.hpp"
#include "mapfkc/planner/planner.hpp"

namespace mapfkc::bench {

/// The K-th of N contiguous slices of the grid, K 1-based (1 <= K <= N).
struct Shard {
  int index = 1;
  int count = 1;
};

/// "K/N" with 1 <= K <= N; InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);

struct BenchConfig {
  std::vector<std::filesystem::path> maps;
  std::vector<int> agents;  // one per map, or one for all
  int instances = 1;
  std::uint64_t seed = 1;
  std::vector<double> speed_steps;
  std::vector<planner::Heuristic> heuristics;
  std::vector<double> fixed_speeds;
  std::vector<double> execute_speeds;  // fixed-speed plans driven with `model` (mode "execute")
  Model model;
  double time_limit_s = 0;          // per run; 0 = none
  double arrival_resolution_s = 0;  // PlannerOptions::arrival_resolution_s
  Shard shard;                      // the slice of the grid to run
  int jobs = 1;                     // runs at a time, each on its own thread
};

struct BenchRow {
  std::string map;  // file name
  int agents = 0;
  int instance = 0;
  std::uint64_t seed = 0;
  std::string mode;        // "kinematic", "fixed" or "execute"
  std::string heuristic;   // empty for fixed
  double speed_step = 0;   // 0 for fixed
  double fixed_speed = 0;  // 0 for kinematic; the planned speed for execute
  bool solved = false;
  double runtime_s = 0;  // execute: planning and execution together
  double sum_of_costs = 0;
  double makespan = 0;
  std::uint64_t expansions = 0;
  bool valid = false;
  std::size_t violations = 0;
};

struct BenchProgress {
  std::size_t done = 0;
  std::size_t total = 0;
  double elapsed_s = 0;
  const BenchRow* last = nullptr;
};

/// Runs in the whole grid, every shard together.
std::size_t bench_run_count(const BenchConfig& config);
/// Runs [first, last) of the grid's order that `shard` selects: shard K of N
/// holds runs floor((K-1)T/N) to floor(KT/N) of T, so the shards in order
/// are the grid.
std::pair<std::size_t, std::size_t> shard_range(std::size_t total, Shard shard);

/// Runs the config's shard of the grid on config.jobs threads; the rows come
/// in grid order whatever the order the runs finish in. The instance of
/// (map, k) is generated with seed + k, so a row names everything needed to
/// rerun it. `progress` is called once per finished run, from the thread
/// that ran it, never from two threads at once.
std::vector<BenchRow> run_bench(const BenchConfig& config,
                                const std::function<void(const BenchProgress&)>& progress);

}  // namespace mapfkc::bench
