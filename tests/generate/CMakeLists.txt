mapfkc_test(test_generate
  SOURCES test_warehouse_map.cpp test_instance_generator.cpp test_octile_search.cpp
          test_disk_instances.cpp
  LIBS mapfkc::generate mapfkc::planner mapfkc::validator)
# plan_checks.hpp: every plan a test produces is checked by the validator.
target_include_directories(test_generate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../planner)
