# The IPOPT peer benchmark (issue "Scale and speed"): built only when
# Debian's coinor-libipopt-dev (ipopt.pc) is installed.  See README.md.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(NOT IPOPT_FOUND)
  message(STATUS "IPOPT not found: ipopt_peer_bench is not built")
  return()
endif()

# The formulation, shared by the benchmark and its test.  IPOPT's headers
# come through an imported target, hence as SYSTEM headers, not held to
# our warning flags.
add_library(vigil_ipopt_peer STATIC trajectory_nlp.cc peer_setup.cc)
target_include_directories(vigil_ipopt_peer PUBLIC
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vigil_ipopt_peer PUBLIC vigil::vigil PkgConfig::IPOPT
                      PRIVATE vigil_warnings)

add_executable(ipopt_peer_bench ipopt_peer_bench.cc)
target_link_libraries(ipopt_peer_bench PRIVATE vigil_ipopt_peer
                      benchmark::benchmark benchmark::benchmark_main
                      vigil_warnings)

# Its test runs with the rest of the suite (ctest) when tests are built
# (the top level calls enable_testing() before adding bench/; without that
# ctest would not see this test).
find_package(GTest 1.12 QUIET)
if(VIGIL_BUILD_TESTS AND GTest_FOUND)
  add_executable(ipopt_trajectory_nlp_test trajectory_nlp_test.cc)
  target_link_libraries(ipopt_trajectory_nlp_test PRIVATE vigil_ipopt_peer
                        GTest::gtest_main vigil_warnings)
  include(GoogleTest)
  gtest_discover_tests(ipopt_trajectory_nlp_test DISCOVERY_TIMEOUT 60)
endif()

# The suite's references (bench/suite/compute_references.py): IPOPT's best
# feasible objective on one scenario.  The initial repair's route round the
# zones is internal to the library, hence lib/ on the include path.
add_executable(ipopt_reference ipopt_reference.cc)
target_include_directories(ipopt_reference PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ipopt_reference PRIVATE vigil_ipopt_peer vigil_warnings)
