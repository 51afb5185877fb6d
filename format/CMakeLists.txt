mapfkc_part(format
  src/common_fields.cpp
  src/csv_text.cpp
  src/disk_fit.cpp
  src/grid.cpp
  src/instance.cpp
  src/json_cursor.cpp
  src/json_stream.cpp
  src/motion.cpp
  src/movingai.cpp
  src/number_text.cpp
  src/plan.cpp
  src/plan_digest.cpp
  src/report.cpp
  src/stream_reader.cpp
  src/text_lines.cpp
  src/violation_type.cpp
)
target_link_libraries(mapfkc_format PUBLIC mapfkc::base nlohmann_json::nlohmann_json)
# disk_fit.hpp is the clearance geometry generate and planner share, no
# part of what a library user calls: built with the rest, not installed.
set_target_properties(mapfkc_format PROPERTIES MAPFKC_INTERNAL_HEADERS disk_fit.hpp)
