# Two targets: the `mapfkc` binary, which never links the renderer, and the
# drawing module mapfkc-draw.so (render, chart, demo, bench --plot) that the
# binary loads only when a command draws (draw_module.hpp).
include(GNUInstallDirs)
# Where an installed binary finds the module, relative to its own folder.
file(RELATIVE_PATH MAPFKC_DRAW_MODULE_DIR
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/mapfkc)

find_package(Threads REQUIRED)

add_executable(mapfkc
  src/main.cpp
  src/cli_common.cpp
  src/command_bench.cpp
  src/command_convert.cpp
  src/command_diff.cpp
  src/command_execute.cpp
  src/command_generate.cpp
  src/command_plan.cpp
  src/command_validate.cpp
  src/junit_report.cpp
  src/import_flags.cpp
  src/draw_module.cpp
  src/command_report.cpp
)
target_compile_definitions(mapfkc PRIVATE MAPFKC_VERSION="${PROJECT_VERSION}"
  MAPFKC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MAPFKC_DRAW_MODULE_DIR="${MAPFKC_DRAW_MODULE_DIR}")
target_link_libraries(mapfkc PRIVATE mapfkc::format mapfkc::import mapfkc::generate mapfkc::planner
  mapfkc::execute mapfkc::validator mapfkc::review mapfkc::bench CLI11::CLI11 Threads::Threads ${CMAKE_DL_LIBS})
mapfkc_warnings(mapfkc)
# The binary sits at build/mapfkc, where the Makefile and the docs look.
set_target_properties(mapfkc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The "runtime" component (CMAKE_INSTALL_DEFAULT_COMPONENT_NAME): the
# package mapfkc; the module sits where MAPFKC_DRAW_MODULE_DIR points.
install(TARGETS mapfkc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Without the drawing module (-DMAPFKC_RENDER=OFF) the binary says, for a
# drawing command, that it is not built (draw_module.cpp).
if(NOT MAPFKC_RENDER)
  target_compile_definitions(mapfkc PRIVATE MAPFKC_NO_DRAW_MODULE)
  return()
endif()

# The commands that draw. Their symbols stay inside the module (hidden), so
# its copies of the format layer never clash with the binary's.
add_library(mapfkc_draw MODULE
  src/draw_module_entry.cpp
  src/bench_plot.cpp
  src/cli_common.cpp
  src/command_chart.cpp
  src/command_demo.cpp
  src/command_heatmap.cpp
  src/command_render.cpp
  src/import_flags.cpp
  src/review_pictures.cpp
)
target_compile_definitions(mapfkc_draw PRIVATE MAPFKC_VERSION="${PROJECT_VERSION}"
  MAPFKC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(mapfkc_draw PRIVATE mapfkc::format mapfkc::import mapfkc::planner mapfkc::validator
  mapfkc::review mapfkc::bench mapfkc::render CLI11::CLI11)
target_link_options(mapfkc_draw PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
set_target_properties(mapfkc_draw PROPERTIES PREFIX "" OUTPUT_NAME mapfkc-draw
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
mapfkc_warnings(mapfkc_draw)
# `mapfkc` alone cannot draw: building it builds the module too.
add_dependencies(mapfkc mapfkc_draw)
install(TARGETS mapfkc_draw LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mapfkc)
