# `cpack -G DEB` in the build folder: Debian packages from the install
# rules. mapfkc (the "runtime" component: the binary and what it loads) with
# its shared-library dependencies found by dpkg-shlibdeps; libmapfkc-dev
# (the "development" component: headers, static libraries, CMake package)
# depending on the -dev packages its CMake package finds; python3-mapfkc
# (the "python" component, when MAPFKC_PYTHON is ON: `import mapfkc` for
# Debian's python3, in /usr/lib/python3/dist-packages).
set(CPACK_PACKAGE_NAME mapfkc)
set(CPACK_PACKAGE_VENDOR "mapfkc")
set(CPACK_PACKAGE_CONTACT "mapfkc maintainers <mapfkc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Multi-agent path finding with kinematic constraints: planner, validator, renderer")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# The licence: SPDX Apache-2.0. Each package carries Debian's machine-readable
# copyright file naming it (the full text is Debian's common-licenses copy).
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
foreach(component runtime development python)
  if(component STREQUAL "python" AND NOT MAPFKC_PYTHON)
    continue()
  endif()
  set(package_runtime mapfkc)
  set(package_development libmapfkc-dev)
  set(package_python python3-mapfkc)
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/copyright
    DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package_${component}} COMPONENT ${component})
endforeach()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
if(MAPFKC_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME mapfkc)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME libmapfkc-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# Debian's names for what the CMake package's find_dependency() calls look for.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "nlohmann-json3-dev (>= 3.10), libyaml-cpp-dev, libpugixml-dev")
if(MAPFKC_RENDER)
  string(APPEND CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ", libopencv-dev, libosmesa6-dev, pkg-config")
endif()
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SUGGESTS "mapfkc (= ${PROJECT_VERSION})")

if(MAPFKC_PYTHON)
  # The module is built for one Python minor version (its file name says which).
  math(EXPR Python3_VERSION_MINOR_NEXT "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-mapfkc)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR_NEXT}), python3-numpy")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "python3-pandas, python3-matplotlib, mapfkc (= ${PROJECT_VERSION})")
endif()

include(CPack)
