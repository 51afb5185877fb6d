# The benchmark harness of the paper's experiment: the grid of maps, seeds,
# heuristics, speed steps and fixed speeds, its shards and parallel runs,
# and its CSV. Every plan it makes is validated; `mapfkc bench` is its
# command, `bench --plot` draws its CSV through the drawing module.
find_package(Threads REQUIRED)

add_library(mapfkc_bench STATIC
  src/bench_csv.cpp
  src/bench_runner.cpp
  src/parallel_runs.cpp
)
add_library(mapfkc::bench ALIAS mapfkc_bench)
target_include_directories(mapfkc_bench PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mapfkc_bench PUBLIC mapfkc::format mapfkc::planner
  PRIVATE mapfkc::generate mapfkc::execute mapfkc::validator Threads::Threads)
mapfkc_warnings(mapfkc_bench)
