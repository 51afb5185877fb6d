// The bench's CSV: one row per run, in grid order, under one header line.
// Written by `mapfkc bench --csv` (every shard writes its own header) and
// read back by `mapfkc bench --merge`, which refuses what it did not write.
// Fields are RFC 4180: a map name with a comma, a quote or a line break is
// written between double quotes, its quotes doubled.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/bench/bench_runner.hpp"

namespace mapfkc::bench {

/// The header line, without its newline.
extern const std::string_view kBenchCsvHeader;

/// The header, then one line per row; numbers with 10 significant digits.
std::string format_bench_csv(const std::vector<BenchRow>& rows);

/// Rows from a CSV that format_bench_csv wrote; `file` names it in errors.
/// InputError at "line L, column C" on a wrong header, a wrong number of
/// fields or a value that is not of its column's kind. Blank lines at the
/// end are ignored.
std::vector<BenchRow> parse_bench_csv(std::string_view text, const std::string& file);
std::vector<BenchRow> read_bench_csv(const std::filesystem::path& path);

/// The rows of `files` in the order given, as one CSV (`bench --merge`).
/// InputError, naming both files, when two hold the same run (a shard given
/// twice) or when they come from different grids, as far as the rows show:
/// the first seed (seed − instance), the agents on a map, and the speed
/// steps, heuristics and fixed speeds an instance runs. (The model and the
/// time limit are not in the CSV; those differences cannot be seen.)
std::vector<BenchRow> merge_bench_csvs(const std::vector<std::string>& files);

/// A run's settings as a person reads them: "kinematic h2 step 0.5" or
/// "fixed speed 2".
std::string bench_run_label(const BenchRow& row);

}  // namespace mapfkc::bench
