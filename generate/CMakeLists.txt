add_library(mapfkc_generate
  src/disk_placement.cpp
  src/instance_generator.cpp
  src/octile_search.cpp
  src/warehouse_map.cpp
)
add_library(mapfkc::generate ALIAS mapfkc_generate)
target_include_directories(mapfkc_generate PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mapfkc_generate PUBLIC mapfkc::format)
mapfkc_warnings(mapfkc_generate)
