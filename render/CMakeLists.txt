add_library(mapfkc_render INTERFACE)
add_library(mapfkc::render ALIAS mapfkc_render)
target_link_libraries(mapfkc_render INTERFACE mapfkc::format)
