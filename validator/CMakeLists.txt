# The independent judge: it links the format layer only, never the planner.
mapfkc_part(validator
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
target_link_libraries(mapfkc_validator PUBLIC mapfkc::format)
# A user judges and samples plans through these; the sweep's pieces and
# the contact, collision and obstacle tests are the judge's own.
set_target_properties(mapfkc_validator PROPERTIES
  MAPFKC_PUBLIC_HEADERS "validator.hpp;report_text.hpp;sample.hpp")
