mapfkc_test(test_generate
  SOURCES test_warehouse_map.cpp test_instance_generator.cpp test_octile_search.cpp
  LIBS mapfkc::generate)
