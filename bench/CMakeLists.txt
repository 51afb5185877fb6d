# The benchmark harness of the paper's experiment: the grid of maps, seeds,
# heuristics, speed steps and fixed speeds, its shards and parallel runs,
# and its CSV. Every plan it makes is validated; `mapfkc bench` is its
# command, `bench --plot` draws its CSV through the drawing module.
find_package(Threads REQUIRED)

mapfkc_part(bench
  src/bench_csv.cpp
  src/bench_runner.cpp
  src/parallel_runs.cpp
)
target_link_libraries(mapfkc_bench PUBLIC mapfkc::format mapfkc::planner
  PRIVATE mapfkc::generate mapfkc::execute mapfkc::validator Threads::Threads)
