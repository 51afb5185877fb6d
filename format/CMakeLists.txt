add_library(mapfkc_format
  src/aasipp_import.cpp
  src/ccbs_import.cpp
  src/classical_path.cpp
  src/common_fields.cpp
  src/file_io.cpp
  src/grid.cpp
  src/importer.cpp
  src/input_error.cpp
  src/instance.cpp
  src/json_cursor.cpp
  src/json_stream.cpp
  src/lacam_import.cpp
  src/libmrp_import.cpp
  src/lorr_import.cpp
  src/map_file.cpp
  src/message_text.cpp
  src/movingai.cpp
  src/paths_import.cpp
  src/plan.cpp
  src/plan_digest.cpp
  src/report.cpp
  src/section_path.cpp
  src/signal_cleanup.cpp
  src/stream_reader.cpp
  src/text_lines.cpp
  src/tracker_import.cpp
  src/violation_type.cpp
  src/xml_input.cpp
  src/xml_sections.cpp
)
add_library(mapfkc::format ALIAS mapfkc_format)
target_include_directories(mapfkc_format PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mapfkc_format PUBLIC nlohmann_json::nlohmann_json)
# The foreign-format parsers stay private: no public header includes them.
target_link_libraries(mapfkc_format PRIVATE yaml-cpp pugixml::pugixml)
mapfkc_warnings(mapfkc_format)
