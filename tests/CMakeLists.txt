find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# vigil_add_test(NAME source...) builds one gtest program and registers its
# tests with ctest.  VIGIL_FIXTURES_DIR points at the authors' saved runs.
set(VIGIL_FIXTURES_DIR "${PROJECT_SOURCE_DIR}/../shared/fixtures" CACHE PATH
    "Folder of the authors' saved runs (seed_*.json)")
function(vigil_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vigil::vigil vigil_test_support
                        GTest::gtest_main vigil_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib)
  target_compile_definitions(${name} PRIVATE
    VIGIL_FIXTURES_DIR="${VIGIL_FIXTURES_DIR}"
    VIGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Source to add to a test program that counts heap allocations
# (support/heap_counter.h).
set(VIGIL_HEAP_COUNTER ${CMAKE_CURRENT_SOURCE_DIR}/support/heap_counter.cc)

add_library(vigil_test_support INTERFACE)
target_include_directories(vigil_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vigil_test_support INTERFACE nlohmann_json::nlohmann_json)

file(GLOB _parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
foreach(part IN LISTS _parts)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${part}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
