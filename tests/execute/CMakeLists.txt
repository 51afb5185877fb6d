mapfkc_test(test_execute
  SOURCES test_executor.cpp test_footprint.cpp test_motion_profile.cpp test_imports.cpp
    test_repair.cpp test_passing.cpp test_source_path.cpp
  LIBS mapfkc::execute mapfkc::import mapfkc::planner mapfkc::generate mapfkc::validator)
