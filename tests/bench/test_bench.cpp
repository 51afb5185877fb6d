// The bench part's pieces without the CLI: the grid's shards, its CSV read
// back as written, and parallel runs in order (tests/cli/test_bench_command.cpp
// runs `mapfkc bench` itself).
#include <doctest/doctest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "mapfkc/bench/bench_csv.hpp"
#include "mapfkc/bench/bench_runner.hpp"
#include "mapfkc/bench/parallel_runs.hpp"
#include "test_support.hpp"

using namespace mapfkc::bench;

namespace {

BenchRow sample_row(int instance) {
  BenchRow r;
  r.map = "map3.map";
  r.agents = 30;
  r.instance = instance;
  r.seed = 1 + static_cast<std::uint64_t>(instance);
  r.mode = "kinematic";
  r.heuristic = "h2";
  r.speed_step = 0.5;
  r.solved = true;
  r.runtime_s = 0.1234567891;
  r.sum_of_costs = 1234.5;
  r.makespan = 98.25;
  r.expansions = 4567;
  r.valid = true;
  return r;
}

}  // namespace

TEST_CASE("the shards of a grid, in order, cover it once") {
  for (std::size_t total : {0u, 1u, 7u, 100u}) {
    for (int count : {1, 2, 3, 8}) {
      std::size_t next = 0;
      for (int k = 1; k <= count; ++k) {
        const auto [first, last] = shard_range(total, Shard{k, count});
        CHECK(first == next);
        CHECK(last >= first);
        next = last;
      }
      CHECK(next == total);
    }
  }
  CHECK(parse_shard("2/3").index == 2);
  CHECK(parse_shard("2/3").count == 3);
  for (const char* bad : {"0/3", "4/3", "a/3", "3", "1/0", ""}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_shard(bad), mapfkc::InputError);
  }
}

TEST_CASE("a bench CSV reads back as the rows it was written from") {
  const std::vector<BenchRow> rows = {sample_row(0), sample_row(1)};
  const std::string text = format_bench_csv(rows);
  CHECK(text.rfind(std::string(kBenchCsvHeader) + "\n", 0) == 0);
  const std::vector<BenchRow> back = parse_bench_csv(text, "rows.csv");
  REQUIRE(back.size() == 2);
  CHECK(back[1].instance == 1);
  CHECK(back[1].seed == 2);
  CHECK(back[1].heuristic == "h2");
  CHECK(back[1].runtime_s == doctest::Approx(0.1234567891).epsilon(1e-9));
  CHECK(format_bench_csv(back) == text);
  CHECK(bench_run_label(back[0]) == "kinematic h2 step 0.5");
  // A row cut short is refused at its line.
  const std::string cut = text.substr(0, text.rfind(','));
  mapfkc::test::expect_input_error([&] { parse_bench_csv(cut, "rows.csv"); }, "rows.csv");
  mapfkc::test::expect_input_error([&] { parse_bench_csv(cut, "rows.csv"); }, "line 3");
}

TEST_CASE("parallel runs call every task once and rethrow the first failure") {
  std::vector<int> seen(50, 0);
  std::vector<std::size_t> finished;
  run_parallel(
      seen.size(), 2, [&](std::size_t i) { ++seen[i]; },
      [&](std::size_t i) { finished.push_back(i); });
  for (int n : seen) CHECK(n == 1);
  CHECK(finished.size() == seen.size());
  std::atomic<int> ran{0};
  CHECK_THROWS_AS(run_parallel(
                      100, 2,
                      [&](std::size_t i) {
                        ++ran;
                        if (i == 3) throw std::runtime_error("task 3");
                      },
                      [](std::size_t) {}),
                  std::runtime_error);
  CHECK(ran.load() < 100);
  CHECK(available_cores() >= 1);
}
