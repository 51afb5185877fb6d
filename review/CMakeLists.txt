# The review page: one self-contained HTML folder of a plan's verdict, with
# its canvas replay, tables, script and style. Needs only format/: the
# pictures beside the page come from whoever can draw them (cli's drawing
# module), so a build without OpenGL or OpenCV still writes the page.
mapfkc_part(review
  src/html_text.cpp
  src/review.cpp
  src/review_execution.cpp
  src/review_page.cpp
  src/replay_runs.cpp
  src/review_replay.cpp
  src/review_sheet.cpp
  src/review_table.cpp
  src/review_tasks.cpp
)

# The page's CSS and script live as files in page/ and are compiled in as
# string constants (mapfkc_review_page/page_assets.hpp).
set(page_files ${CMAKE_CURRENT_SOURCE_DIR}/page/review.css ${CMAKE_CURRENT_SOURCE_DIR}/page/number_text.js
  ${CMAKE_CURRENT_SOURCE_DIR}/page/review.js
  ${CMAKE_CURRENT_SOURCE_DIR}/page/replay_motion.js ${CMAKE_CURRENT_SOURCE_DIR}/page/replay_tasks.js
  ${CMAKE_CURRENT_SOURCE_DIR}/page/replay.js)
set(page_header ${CMAKE_CURRENT_BINARY_DIR}/generated/mapfkc_review_page/page_assets.hpp)
add_custom_command(OUTPUT ${page_header}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${page_files}" -DOUT=${page_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  DEPENDS ${page_files} ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  COMMENT "Embedding the review page's CSS and script"
  VERBATIM)
target_sources(mapfkc_review PRIVATE ${page_header})
target_include_directories(mapfkc_review PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
  ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mapfkc_review PUBLIC mapfkc::format)
