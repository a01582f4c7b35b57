# VIGIL_BUILD_PYTHON: the `vigil` Python module (pybind11).  On by default
# when Debian's pybind11 and Python 3 (with its headers) are found, except in
# sanitizer builds: an ASan-instrumented module cannot be loaded into an
# uninstrumented interpreter.
#
# Python: /usr/bin/python3 when present (the system interpreter, whose numpy
# and pytest come from Debian), else the first found; override with
# -DPython3_EXECUTABLE=...
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python 3 interpreter")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)  # pybind11 uses the Python3 found above
  find_package(pybind11 2.10 CONFIG QUIET)
endif()

set(_vigil_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND
   AND NOT "${CMAKE_CXX_FLAGS}" MATCHES "-fsanitize")
  set(_vigil_python_default ON)
endif()
option(VIGIL_BUILD_PYTHON "Build the vigil Python module (pybind11)"
       ${_vigil_python_default})
if(VIGIL_BUILD_PYTHON AND NOT (Python3_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "VIGIL_BUILD_PYTHON needs Python 3 (with headers) and "
                      "pybind11 (tools/setup.sh installs them)")
endif()

if(VIGIL_BUILD_PYTHON)
  # Where `cmake --install` puts the package, relative to the prefix: the
  # interpreter's own layout (Debian: lib/python3.X/dist-packages, which
  # Debian's python3 searches under /usr/local; elsewhere site-packages).
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
      "import sysconfig; p = sysconfig.get_path('platlib'); print('dist-packages' if p.endswith('dist-packages') else 'site-packages')"
    OUTPUT_VARIABLE _vigil_site_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(VIGIL_PYTHON_INSTALL_DIR
      "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_vigil_site_dir}"
      CACHE STRING "Install folder of the vigil Python package, relative to the prefix")
endif()
