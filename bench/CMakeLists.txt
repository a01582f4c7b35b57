# Google Benchmark programs.
add_subdirectory(suite)  # the solver benchmark suite; needs no Google Benchmark
find_package(benchmark 1.7 QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks are not built")
  return()
endif()

function(vigil_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vigil::vigil benchmark::benchmark
                        benchmark::benchmark_main vigil_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib
                             ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

vigil_add_benchmark(objective_bench objective_bench.cc)
target_compile_definitions(objective_bench
                           PRIVATE VIGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vigil_add_benchmark(solver_bench solver_bench.cc)
vigil_add_benchmark(setup_bench setup_bench.cc)
vigil_add_benchmark(plan_write_bench plan_write_bench.cc)
vigil_add_benchmark(ordering_bench ordering_bench.cc)

# CI smoke runs: the smallest size of each benchmark, so that they keep
# building and running (the full sweep is in docs/benchmarks.md).
if(VIGIL_BUILD_TESTS)
  add_test(NAME bench.objective_smoke COMMAND objective_bench
           --benchmark_filter=agents:3/ --benchmark_min_time=0.01)
  add_test(NAME bench.solver_smoke COMMAND solver_bench
           --benchmark_filter=agents:3/ --benchmark_min_time=0.01)
  add_test(NAME bench.setup_smoke COMMAND setup_bench
           --benchmark_filter=meetings:1250|agents:1000/
           --benchmark_min_time=0.01)
  add_test(NAME bench.plan_write_smoke COMMAND plan_write_bench
           --benchmark_filter=agents:3/ --benchmark_min_time=0.01)
  add_test(NAME bench.ordering_smoke COMMAND ordering_bench
           --benchmark_filter=agents:3/ --benchmark_min_time=0.01)
endif()
add_subdirectory(ipopt)  # built only when IPOPT is installed
