# Headless replay videos (OSMesa offscreen OpenGL, encoded by OpenCV) and
# velocity-profile charts (OpenCV drawing).
find_package(Threads REQUIRED)

mapfkc_part(render
  src/bar_legend.cpp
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
  src/line_plot.cpp
  src/motion_sampler.cpp
  src/osmesa_context.cpp
  src/output_file.cpp
  src/replay_frames.cpp
  src/scene_renderer.cpp
  src/sheet.cpp
  src/text_drawing.cpp
  src/video.cpp
  src/video_encoder.cpp
  src/violation_timeline.cpp
)
target_include_directories(mapfkc_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# libOSMesa carries the whole GL API itself; linking libGL beside it would
# bring in the GLVND dispatcher, which needs a display.
target_compile_definitions(mapfkc_render PRIVATE GL_GLEXT_PROTOTYPES)
# The motion drawn is the plan's law (format/motion.hpp); the validator gives
# only the order of the pieces of an agent whose times go backwards.
target_link_libraries(mapfkc_render PUBLIC mapfkc::format
  PRIVATE mapfkc::validator ${OpenCV_LIBS} PkgConfig::OSMESA Threads::Threads)
target_include_directories(mapfkc_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
