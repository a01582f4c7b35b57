# Google Benchmark programs.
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
