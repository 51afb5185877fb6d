# The Python module's prerequisites: Python 3 (interpreter and the headers of
# extension modules) and pybind11's CMake package. MAPFKC_PYTHON defaults to
# ON when both are found, OFF (with a note) otherwise; ON given explicitly
# makes a missing one an error. MAPFKC_PYTHON_INSTALL_DIR is where
# `cmake --install` puts the package, relative to the prefix.

# pybind11, numpy and pytest come from Debian's packages, which serve Debian's
# interpreter; another python3 first on PATH (pyenv, a venv) would build for
# itself and run the tests without them. -DPython3_EXECUTABLE=… chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()

set(mapfkc_python_found FALSE)
if(MAPFKC_SANITIZE)
  # An instrumented module cannot be loaded into an uninstrumented python3.
  if(MAPFKC_PYTHON)
    message(FATAL_ERROR "MAPFKC_PYTHON needs MAPFKC_SANITIZE OFF")
  endif()
elseif(NOT DEFINED MAPFKC_PYTHON OR MAPFKC_PYTHON)
  find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    # After Python3: pybind11 then uses this interpreter (its FindPython mode).
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(mapfkc_python_found TRUE)
  endif()
endif()

option(MAPFKC_PYTHON "Build the Python module (needs Python 3 headers and pybind11)"
  ${mapfkc_python_found})
if(MAPFKC_PYTHON AND NOT mapfkc_python_found)
  if(Python3_FOUND)
    message(FATAL_ERROR "MAPFKC_PYTHON is ON but pybind11 (pybind11-dev) was not found")
  endif()
  message(FATAL_ERROR "MAPFKC_PYTHON is ON but Python 3's headers (python3-dev) were not found")
elseif(NOT MAPFKC_PYTHON AND NOT MAPFKC_SANITIZE AND NOT DEFINED CACHE{mapfkc_python_noted})
  message(STATUS "The Python module is not built (python3-dev or pybind11-dev missing, or "
    "-DMAPFKC_PYTHON=OFF); with both installed, -DMAPFKC_PYTHON=ON builds it")
  set(mapfkc_python_noted TRUE CACHE INTERNAL "")
endif()

if(MAPFKC_PYTHON)
  # Relative to the prefix: Debian's scheme (lib/python3/dist-packages, where
  # /usr/bin/python3 looks under /usr) where the interpreter has it, else
  # the standard one (lib/python3.X/site-packages).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig as s; n = 'deb_system' if 'deb_system' in s.get_scheme_names() else 'posix_prefix'; print(s.get_path('platlib', n, vars={'base': '.', 'platbase': '.'}).removeprefix('./'))"
    OUTPUT_VARIABLE mapfkc_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR mapfkc_python_dir STREQUAL "")
    message(FATAL_ERROR "cannot ask ${Python3_EXECUTABLE} for its site-packages folder")
  endif()
  set(MAPFKC_PYTHON_INSTALL_DIR ${mapfkc_python_dir} CACHE STRING
    "Where the Python package is installed, relative to the prefix")
endif()
