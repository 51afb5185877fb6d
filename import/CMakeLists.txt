# The readers of other planners' outputs (mapfkc::import): each turns one
# tool's file into a mapfkc Plan, which the validator then judges like any
# other. The project's own formats stay in mapfkc::format.
mapfkc_part(import
  src/aasipp_import.cpp
  src/ccbs_import.cpp
  src/classical_path.cpp
  src/importer.cpp
  src/lacam_import.cpp
  src/libmrp_import.cpp
  src/lorr_import.cpp
  src/lorr_tasks.cpp
  src/map_file.cpp
  src/paths_import.cpp
  src/section_path.cpp
  src/tracker_import.cpp
  src/xml_input.cpp
  src/xml_sections.cpp
)
target_link_libraries(mapfkc_import PUBLIC mapfkc::format)
# The foreign-format parsers stay private: no public header includes them.
target_link_libraries(mapfkc_import PRIVATE yaml-cpp pugixml::pugixml)
# Every importer and the grid-path writer are public; the section timing
# the XML importers share is their own.
set_target_properties(mapfkc_import PROPERTIES MAPFKC_PUBLIC_HEADERS
  "importer.hpp;map_file.hpp;classical_path.hpp;lacam_import.hpp;lorr_import.hpp;tracker_import.hpp;libmrp_import.hpp;ccbs_import.hpp;aasipp_import.hpp;paths_import.hpp")
