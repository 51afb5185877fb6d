# The Python package `mapfkc`: the extension module _mapfkc (pybind11) with
# __init__.py and its type stub beside it. In the build tree it sits in
# build/python/mapfkc (PYTHONPATH=build/python); `cmake --install` puts it
# in MAPFKC_PYTHON_INSTALL_DIR under the prefix (component "python").
set(package_dir ${PROJECT_BINARY_DIR}/python/mapfkc)

# NO_EXTRAS: no link-time optimisation or stripping (slow links, and the
# libraries are built without LTO anyway); symbols hidden below.
pybind11_add_module(mapfkc_python MODULE NO_EXTRAS
  src/module.cpp
  src/bind_execute.cpp
  src/bind_import.cpp
  src/bind_plan.cpp
  src/bind_planner.cpp
  src/bind_report.cpp
)
target_link_libraries(mapfkc_python PRIVATE mapfkc::format mapfkc::import mapfkc::generate
  mapfkc::planner mapfkc::execute mapfkc::validator)
target_compile_definitions(mapfkc_python PRIVATE MAPFKC_VERSION="${PROJECT_VERSION}")
set_target_properties(mapfkc_python PROPERTIES OUTPUT_NAME _mapfkc
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(mapfkc_python PRIVATE -Wl,--exclude-libs,ALL)
mapfkc_warnings(mapfkc_python)

set(package_files __init__.py __init__.pyi py.typed)
foreach(file ${package_files})
  configure_file(mapfkc/${file} ${package_dir}/${file} COPYONLY)
endforeach()
configure_file(mapfkc/_built_for.py.in ${package_dir}/_built_for.py @ONLY)

install(TARGETS mapfkc_python LIBRARY DESTINATION ${MAPFKC_PYTHON_INSTALL_DIR}/mapfkc
  COMPONENT python)
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/mapfkc/)
install(FILES ${package_files} ${package_dir}/_built_for.py
  DESTINATION ${MAPFKC_PYTHON_INSTALL_DIR}/mapfkc COMPONENT python)
