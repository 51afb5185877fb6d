// The benchmark grid of the paper's experiment (Section 5): for each map and
// seeded instance, every heuristic x speed step with SIPP-MAPFKC and every
// fixed speed with the baseline; every plan validated.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mapfkc/format/model.hpp"
#include "mapfkc/planner/planner.hpp"

namespace mapfkc::cli {

struct BenchConfig {
  std::vector<std::filesystem::path> maps;
  std::vector<int> agents;  // one per map, or one for all
  int instances = 1;
  std::uint64_t seed = 1;
  std::vector<double> speed_steps;
  std::vector<planner::Heuristic> heuristics;
  std::vector<double> fixed_speeds;
  Model model;
  double time_limit_s = 0;          // per run; 0 = none
  double arrival_resolution_s = 0;  // PlannerOptions::arrival_resolution_s
};

struct BenchRow {
  std::string map;  // file name
  int agents = 0;
  int instance = 0;
  std::uint64_t seed = 0;
  std::string mode;        // "kinematic" or "fixed"
  std::string heuristic;   // empty for fixed
  double speed_step = 0;   // 0 for fixed
  double fixed_speed = 0;  // 0 for kinematic
  bool solved = false;
  double runtime_s = 0;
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

std::size_t bench_run_count(const BenchConfig& config);
/// Runs the grid in a fixed order; the instance of (map, k) is generated
/// with seed + k, so a row names everything needed to rerun it.
std::vector<BenchRow> run_bench(const BenchConfig& config,
                                const std::function<void(const BenchProgress&)>& progress);

std::string format_bench_csv(const std::vector<BenchRow>& rows);

}  // namespace mapfkc::cli
