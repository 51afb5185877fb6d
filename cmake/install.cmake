# Installing mapfkc: the libraries mapfkc::base, ::format, ::import, ::generate,
# ::planner, ::execute, ::validator, ::review and ::render (without it when MAPFKC_RENDER is OFF)
# with their public headers, and a CMake package
# (find_package(mapfkc 0.3 REQUIRED COMPONENTS validator)) whose components
# are those libraries. Each component's find_dependency() calls are derived
# from what its target links, so a dependency added to a component's
# CMakeLists.txt reaches the package without an edit here. Installs without
# a COMPONENT (the binary, the drawing module) are the "runtime" component;
# everything here is "development"; the Python package (python/) is
# "python". `cpack -G DEB` packages each (packaging.cmake).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MAPFKC_COMPONENTS base format import generate planner execute validator review bench)  # dependencies first
if(MAPFKC_RENDER)
  list(APPEND MAPFKC_COMPONENTS render)
endif()
set(MAPFKC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mapfkc)

# The CMake lines that make `dep` (one entry of a target's LINK_LIBRARIES)
# available to a consumer, appended to `code`; a component of ours is added
# to `components` instead. Imported targets map to their package by name:
# Ns::Name -> find_dependency(Ns), opencv_x -> OpenCV component x,
# PkgConfig::X -> the pkg-config module x, a plain name X -> package X when
# find_package(X) ran (X_DIR is set); other names go to the linker as they are.
function(mapfkc_dependency_code dep out_code out_components)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
  if(dep MATCHES "^mapfkc(::|_)(.*)$")
    set(${out_components} ${${out_components}} ${CMAKE_MATCH_2} PARENT_SCOPE)
    return()
  endif()
  if(dep MATCHES "^opencv_(.*)$")  # one find_dependency(OpenCV) for all, below
    set(${out_code}_opencv ${${out_code}_opencv} ${CMAKE_MATCH_1} PARENT_SCOPE)
    return()
  elseif(dep MATCHES "^PkgConfig::(.*)$")
    string(TOLOWER "${CMAKE_MATCH_1}" module)
    string(CONCAT line "find_dependency(PkgConfig)\n"
      "  pkg_check_modules(${CMAKE_MATCH_1} QUIET IMPORTED_TARGET ${module})\n"
      "  if(NOT ${CMAKE_MATCH_1}_FOUND)\n    set(mapfkc_FOUND FALSE)\n"
      "    set(mapfkc_NOT_FOUND_MESSAGE \"pkg-config module ${module} not found\")\n"
      "    return()\n  endif()")
  elseif(dep MATCHES "^([^:]+)::")
    set(line "find_dependency(${CMAKE_MATCH_1})")
  elseif(DEFINED ${dep}_DIR)  # a package's plain-named target, e.g. yaml-cpp
    set(line "find_dependency(${dep})")
  else()
    return()  # a library name or a flag for the linker
  endif()
  set(${out_code} "${${out_code}}  ${line}\n" PARENT_SCOPE)
endfunction()

set(MAPFKC_COMPONENT_BLOCKS "")
set(MAPFKC_LOAD_BLOCKS "")
foreach(component ${MAPFKC_COMPONENTS})
  set(target mapfkc_${component})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT mapfkc-${component}-targets COMPONENT development
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # Every public header, unless the part names those a user needs
  # (MAPFKC_PUBLIC_HEADERS, relative to include/mapfkc/<part>/) or those
  # it shares only with other parts (MAPFKC_INTERNAL_HEADERS, left out).
  get_target_property(source_dir ${target} SOURCE_DIR)
  get_target_property(public_headers ${target} MAPFKC_PUBLIC_HEADERS)
  get_target_property(internal_headers ${target} MAPFKC_INTERNAL_HEADERS)
  if(public_headers)
    list(TRANSFORM public_headers PREPEND ${source_dir}/include/mapfkc/${component}/)
    install(FILES ${public_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mapfkc/${component}
      COMPONENT development)
  else()
    set(excluded "")
    foreach(header IN LISTS internal_headers)
      list(APPEND excluded PATTERN ${header} EXCLUDE)
    endforeach()
    install(DIRECTORY ${source_dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
      COMPONENT development ${excluded})
  endif()
  install(EXPORT mapfkc-${component}-targets NAMESPACE mapfkc::
    DESTINATION ${MAPFKC_CMAKE_DIR} COMPONENT development)

  # A static library's private dependencies are its users' link dependencies.
  get_target_property(links ${target} LINK_LIBRARIES)
  set(code "")
  set(code_opencv "")
  set(needs "")
  foreach(dep IN LISTS links)
    mapfkc_dependency_code("${dep}" code needs)
  endforeach()
  if(code_opencv)
    list(JOIN code_opencv " " opencv_components)
    string(PREPEND code "  find_dependency(OpenCV COMPONENTS ${opencv_components})\n")
  endif()
  list(REMOVE_DUPLICATES needs)
  string(APPEND MAPFKC_COMPONENT_BLOCKS "set(_mapfkc_needs_${component} ${needs})\n")
  string(APPEND MAPFKC_LOAD_BLOCKS "if(\"${component}\" IN_LIST _mapfkc_load)\n${code}"
    "  include(\"\${CMAKE_CURRENT_LIST_DIR}/mapfkc-${component}-targets.cmake\")\n"
    "  set(mapfkc_${component}_FOUND TRUE)\nendif()\n")
endforeach()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mapfkcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mapfkcConfig.cmake INSTALL_DESTINATION ${MAPFKC_CMAKE_DIR})
# 0.x: a minor version may break the API, so 0.3 accepts 0.3.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mapfkcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mapfkcConfig.cmake
  ${PROJECT_BINARY_DIR}/mapfkcConfigVersion.cmake
  DESTINATION ${MAPFKC_CMAKE_DIR} COMPONENT development)
