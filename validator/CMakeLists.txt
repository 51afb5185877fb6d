add_library(mapfkc_validator INTERFACE)
add_library(mapfkc::validator ALIAS mapfkc_validator)
target_link_libraries(mapfkc_validator INTERFACE mapfkc::format)
