add_library(mapfkc_planner INTERFACE)
add_library(mapfkc::planner ALIAS mapfkc_planner)
target_link_libraries(mapfkc_planner INTERFACE mapfkc::format)
