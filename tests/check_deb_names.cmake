# The .deb names the docs give are the files `cpack -G DEB` writes: runs
# cpack on this build into a scratch folder and checks every
# NAME_VERSION_ARCH.deb named in README.md and docs/*.md is among them.
# Arguments: -D BUILD_DIR=… -D SOURCE_DIR=… -D PYTHON=ON|OFF (a build
# without the Python module writes no python3-mapfkc package, so its name
# is not checked there).
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
set(out ${BUILD_DIR}/deb-names)
file(REMOVE_RECURSE ${out})
execute_process(
  COMMAND ${CMAKE_CPACK_COMMAND} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${out}
  WORKING_DIRECTORY ${BUILD_DIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack -G DEB failed (${rc}):\n${log}")
endif()
file(GLOB written RELATIVE ${out} ${out}/*.deb)
if(NOT written)
  message(FATAL_ERROR "cpack -G DEB wrote no .deb into ${out}:\n${log}")
endif()
message(STATUS "cpack wrote: ${written}")
file(GLOB docs ${SOURCE_DIR}/docs/*.md)
set(named_any FALSE)
foreach(doc ${SOURCE_DIR}/README.md ${docs})
  file(READ ${doc} text)
  string(REGEX MATCHALL "[a-z0-9][a-z0-9.+-]*_[0-9][0-9.]*_[a-z0-9]+\\.deb" names "${text}")
  foreach(name ${names})
    if(NOT PYTHON AND name MATCHES "^python3-")
      continue()
    endif()
    set(named_any TRUE)
    if(NOT name IN_LIST written)
      message(FATAL_ERROR "${doc} names ${name}; cpack -G DEB writes ${written}")
    endif()
  endforeach()
endforeach()
if(NOT named_any)
  message(FATAL_ERROR "no .deb name found in README.md or docs/*.md: the check checks nothing")
endif()
file(REMOVE_RECURSE ${out})
