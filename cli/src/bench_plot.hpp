// The benchmark's plot, after the paper's Fig. 3: per map, average runtime
// and average sum of costs against the speed step, one line per heuristic,
// horizontal lines for the fixed-speed baselines ("fixed speed V m/s") and
// for executed fixed-speed plans ("execute V m/s"), each its own method.
#pragma once

#include <filesystem>
#include <vector>

#include "mapfkc/bench/bench_runner.hpp"

namespace mapfkc::cli {

/// One pair of panels per map, in the order the maps first appear in
/// `rows` (so rows merged from CSVs plot as well); config.model names the
/// setting in the panel titles.
void write_bench_plot(const std::vector<bench::BenchRow>& rows, const bench::BenchConfig& config,
                      const std::filesystem::path& out_png);

}  // namespace mapfkc::cli
