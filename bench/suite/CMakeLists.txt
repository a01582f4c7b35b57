# The solver benchmark suite's smoke tier (README.md beside this file): a
# handful of the smallest problems, solved by the vigil command and checked
# by its verifier.  The small and full tiers are run by hand.
if(NOT VIGIL_BUILD_TESTS OR NOT TARGET vigil_cli)
  return()
endif()
find_program(VIGIL_SUITE_PYTHON NAMES python3 HINTS /usr/bin)
if(NOT VIGIL_SUITE_PYTHON)
  message(STATUS "python3 not found: the suite smoke test is not registered")
  return()
endif()
add_test(NAME bench.suite_smoke
         COMMAND ${VIGIL_SUITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_suite.py
                 --vigil $<TARGET_FILE:vigil_cli> --tier smoke
                 --out ${CMAKE_CURRENT_BINARY_DIR}/results)
set_tests_properties(bench.suite_smoke PROPERTIES LABELS suite TIMEOUT 120)
# Every problem well formed, every witness plan feasible for its scenario.
add_test(NAME bench.suite_manifest
         COMMAND ${VIGIL_SUITE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_suite.py
                 --vigil $<TARGET_FILE:vigil_cli> --check-manifest)
set_tests_properties(bench.suite_manifest PROPERTIES LABELS suite TIMEOUT 60)
