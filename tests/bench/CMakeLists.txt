mapfkc_test(test_bench
  SOURCES test_bench.cpp
  LIBS mapfkc::bench)
