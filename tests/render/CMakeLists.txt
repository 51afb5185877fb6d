mapfkc_test(test_render
  SOURCES test_motion_sampler.cpp test_violation_timeline.cpp test_chart.cpp test_video.cpp
          test_text_drawing.cpp test_framing.cpp test_sheet.cpp
          test_heatmap.cpp test_frame_overlay.cpp
          synthetic_plan.cpp
  LIBS mapfkc::render mapfkc::validator ${OpenCV_LIBS})
# The tests also check the renderer's internal pieces (sampler, timeline).
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
target_include_directories(test_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# A benchmark, not a test: 300 agents on map3 at 1280x720.
add_executable(bench_render bench_render.cpp synthetic_plan.cpp)
target_link_libraries(bench_render PRIVATE mapfkc::render mapfkc::validator ${OpenCV_LIBS})
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
target_include_directories(bench_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(bench_render PRIVATE MAPFKC_SAMPLES="${PROJECT_SOURCE_DIR}/samples")
mapfkc_warnings(bench_render)
