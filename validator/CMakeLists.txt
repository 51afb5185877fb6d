# The independent judge: it links the format layer only, never the planner.
add_library(mapfkc_validator STATIC
  src/collisions.cpp
  src/contact.cpp
  src/kinematics.cpp
  src/motion.cpp
  src/obstacles.cpp
  src/polynomial.cpp
  src/report_text.cpp
  src/sample.cpp
  src/task_checks.cpp
  src/validator.cpp
)
add_library(mapfkc::validator ALIAS mapfkc_validator)
target_include_directories(mapfkc_validator PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mapfkc_validator PUBLIC mapfkc::format)
mapfkc_warnings(mapfkc_validator)
# A user judges and samples plans through these; the sweep's pieces and
# the contact, collision and obstacle tests are the judge's own.
set_target_properties(mapfkc_validator PROPERTIES
  MAPFKC_PUBLIC_HEADERS "validator.hpp;report_text.hpp;sample.hpp")
