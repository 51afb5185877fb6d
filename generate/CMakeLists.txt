mapfkc_part(generate
  src/disk_placement.cpp
  src/instance_generator.cpp
  src/octile_search.cpp
  src/warehouse_map.cpp
)
target_link_libraries(mapfkc_generate PUBLIC mapfkc::format)
