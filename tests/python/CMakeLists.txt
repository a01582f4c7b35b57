# The Python module's pytest suite, one ctest test per file, run by the
# system interpreter on the built package (VIGIL_PYTHON_PATH).
if(NOT VIGIL_BUILD_PYTHON)
  return()
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest, numpy"
                RESULT_VARIABLE _vigil_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(_vigil_pytest_missing)
  message(WARNING "pytest or numpy missing for ${Python3_EXECUTABLE}: the "
                  "Python tests are not registered (tools/setup.sh)")
  return()
endif()

file(GLOB _vigil_python_tests CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file IN LISTS _vigil_python_tests)
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            ${test_file})
  set_tests_properties(python.${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${VIGIL_PYTHON_PATH};VIGIL_SOURCE_DIR=${PROJECT_SOURCE_DIR};VIGIL_CLI=$<TARGET_FILE:vigil_cli>;MPLBACKEND=Agg"
    TIMEOUT 120)
endforeach()

# The installed package imports from the documented folder under the prefix
# that tests/package installs into.
set(_vigil_prefix ${PROJECT_BINARY_DIR}/tests/package/prefix)
add_test(NAME python.installed_package
  COMMAND "${Python3_EXECUTABLE}" -c
    "import vigil, sys; assert vigil.__file__.startswith(sys.argv[1]), vigil.__file__; vigil.SolverOptions()"
    ${_vigil_prefix}/${VIGIL_PYTHON_INSTALL_DIR})
set_tests_properties(python.installed_package PROPERTIES
  FIXTURES_REQUIRED vigil_installed
  ENVIRONMENT "PYTHONPATH=${_vigil_prefix}/${VIGIL_PYTHON_INSTALL_DIR}")
