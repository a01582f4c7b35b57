cmake_minimum_required(VERSION 3.22)
project(vigil VERSION 0.1.0
  DESCRIPTION "Multi-agent trajectory planning under observation schedules"
  LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VIGIL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VIGIL_BUILD_TOOLS "Build the vigil command" ON)
option(VIGIL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VIGIL_BUILD_EXAMPLES "Build the example programs" ON)
option(VIGIL_WERROR "Treat warnings as errors" OFF)
option(VIGIL_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
include(cmake/VigilPython.cmake)  # VIGIL_BUILD_PYTHON

include(GNUInstallDirs)
if(VIGIL_BUILD_TESTS)
  enable_testing()  # before examples/, which register a test too
endif()
include(cmake/VigilDependencies.cmake)

# Warnings for our own targets only (not for third-party headers).
add_library(vigil_warnings INTERFACE)
target_compile_options(vigil_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VIGIL_WERROR}>:-Werror>)

add_library(vigil)
add_library(vigil::vigil ALIAS vigil)
set_target_properties(vigil PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME vigil
  POSITION_INDEPENDENT_CODE ON)
target_compile_features(vigil PUBLIC cxx_std_20)
target_include_directories(vigil
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/lib)
target_link_libraries(vigil
  PUBLIC Eigen3::Eigen vigil_ceres_jet
  PRIVATE vigil_warnings CHOLMOD::CHOLMOD yaml-cpp nlohmann_json::nlohmann_json
          Threads::Threads)
target_compile_definitions(vigil PRIVATE VIGIL_VERSION="${PROJECT_VERSION}")

foreach(part model objective constraints verify solver io render generate
             audit secure)
  add_subdirectory(lib/${part})
endforeach()

if(VIGIL_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(VIGIL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(VIGIL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VIGIL_BUILD_PYTHON)
  add_subdirectory(python)  # before tests/, which run it
endif()
if(VIGIL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(VIGIL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(cmake/VigilInstall.cmake)
