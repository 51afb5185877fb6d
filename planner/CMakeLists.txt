mapfkc_part(planner
  src/free_space.cpp
  src/goal_heuristic.cpp
  src/grid_domain.cpp
  src/interval_lists.cpp
  src/move_pairs.cpp
  src/planner.cpp
  src/reservation_table.cpp
  src/run_bound.cpp
  src/sipp.cpp
  src/speed_transitions.cpp
  src/straight_run_costs.cpp
  src/sweep.cpp
  src/trajectory.cpp
)
target_link_libraries(mapfkc_planner PUBLIC mapfkc::format)
# A library user needs plan_instance and its options and results; the search
# (Sipp, its open list, the reservation lists, the domains) is the planner's
# own, so only this header is installed (cmake/install.cmake).
set_target_properties(mapfkc_planner PROPERTIES MAPFKC_PUBLIC_HEADERS planner.hpp)
