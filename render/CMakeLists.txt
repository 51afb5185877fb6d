# Headless replay videos (OSMesa offscreen OpenGL, encoded by OpenCV) and
# velocity-profile charts (OpenCV drawing).
find_package(Threads REQUIRED)

add_library(mapfkc_render STATIC
  src/chart.cpp
  src/chart_axes.cpp
  src/chart_legend.cpp
  src/chart_series.cpp
  src/colour_map.cpp
  src/frame_layout.cpp
  src/frame_overlay.cpp
  src/heatmap.cpp
  src/gl_program.cpp
  src/grid_raster.cpp
  src/html_text.cpp
  src/line_plot.cpp
  src/motion_sampler.cpp
  src/osmesa_context.cpp
  src/output_file.cpp
  src/replay_frames.cpp
  src/output_folder.cpp
  src/review.cpp
  src/review_page.cpp
  src/review_replay.cpp
  src/review_sheet.cpp
  src/review_table.cpp
  src/scene_renderer.cpp
  src/sheet.cpp
  src/text_drawing.cpp
  src/video.cpp
  src/video_encoder.cpp
  src/violation_timeline.cpp
)
add_library(mapfkc::render ALIAS mapfkc_render)

# The review page's CSS and script live as files in page/ and are compiled in
# as string constants (mapfkc_render_page/page_assets.hpp).
set(page_files ${CMAKE_CURRENT_SOURCE_DIR}/page/review.css ${CMAKE_CURRENT_SOURCE_DIR}/page/review.js
  ${CMAKE_CURRENT_SOURCE_DIR}/page/replay_motion.js ${CMAKE_CURRENT_SOURCE_DIR}/page/replay.js)
set(page_header ${CMAKE_CURRENT_BINARY_DIR}/generated/mapfkc_render_page/page_assets.hpp)
add_custom_command(OUTPUT ${page_header}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${page_files}" -DOUT=${page_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  DEPENDS ${page_files} ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  COMMENT "Embedding the review page's CSS and script"
  VERBATIM)
target_sources(mapfkc_render PRIVATE ${page_header})
target_include_directories(mapfkc_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(mapfkc_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# libOSMesa carries the whole GL API itself; linking libGL beside it would
# bring in the GLVND dispatcher, which needs a display.
target_compile_definitions(mapfkc_render PRIVATE GL_GLEXT_PROTOTYPES)
# The motion drawn is the validator's (validator/motion.hpp), computed there once.
target_link_libraries(mapfkc_render PUBLIC mapfkc::format
  PRIVATE mapfkc::validator ${OpenCV_LIBS} PkgConfig::OSMESA Threads::Threads)
target_include_directories(mapfkc_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
mapfkc_warnings(mapfkc_render)
