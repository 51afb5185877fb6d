mapfkc_part(execute
  src/cell_order.cpp
  src/executor.cpp
  src/footprint.cpp
  src/motion_profile.cpp
  src/passing_order.cpp
  src/repair.cpp
  src/source_path.cpp
)
# The swept-cell geometry and the free space come from the planner.
target_link_libraries(mapfkc_execute PUBLIC mapfkc::format PRIVATE mapfkc::planner)
# A user drives plans through these; the cell orders, the source's timing
# and the stop profiles are the executor's own (cmake/install.cmake).
set_target_properties(mapfkc_execute PROPERTIES
  MAPFKC_PUBLIC_HEADERS "executor.hpp;repair.hpp;footprint.hpp")
