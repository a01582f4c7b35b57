find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# vigil_add_test(NAME source...) builds one gtest program and registers its
# tests with ctest; their labels come from labels.cmake, like those of every
# other test (see the end of this file).  VIGIL_FIXTURES_DIR points at the
# authors' saved runs.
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

# Labels (labels.cmake, docs/testing.md), given once every folder has been
# read, whichever folder registered the test and however:
# - a GoogleTest program's test names are known only when ctest reads the
#   list that the build wrote, so the program's folder gets a file that
#   ctest reads after that list;
# - ctest reads a folder's plain add_test tests after the files the folder
#   includes, so their labels go into one file, included by the folder that
#   ctest reads last.
# ctest adds these labels to those a test already has.
include(labels.cmake)  # a bad rule fails here

# <dir> and every folder below it, in the order ctest reads them.
function(_vigil_folders out dir)
  set(folders ${dir})
  get_property(subdirectories DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    _vigil_folders(below ${subdirectory})
    list(APPEND folders ${below})
  endforeach()
  set(${out} ${folders} PARENT_SCOPE)
endfunction()

# Writes the call that labels <folder>'s GoogleTest programs at test time.
function(_vigil_label_discovered_tests folder labels_file)
  get_property(targets DIRECTORY ${folder} PROPERTY BUILDSYSTEM_TARGETS)
  set(calls "")
  foreach(target IN LISTS targets)
    get_property(discoveries TARGET ${target}
                 PROPERTY CTEST_DISCOVERED_TEST_COUNTER)
    if(discoveries GREATER 1)
      message(FATAL_ERROR "${target}: gtest_discover_tests called "
        "${discoveries} times; labels.cmake labels one test list per program")
    elseif(discoveries)
      string(APPEND calls "vigil_label_tests(${target} \${${target}_TESTS})\n")
    endif()
  endforeach()
  if(calls)
    get_property(binary_dir DIRECTORY ${folder} PROPERTY BINARY_DIR)
    set(script ${binary_dir}/vigil_test_labels.cmake)
    file(WRITE ${script} "include(\"${labels_file}\")\n${calls}")
    set_property(DIRECTORY ${folder} APPEND PROPERTY TEST_INCLUDE_FILES
                 ${script})
  endif()
endfunction()

function(vigil_label_all_tests)
  set(labels_file ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/labels.cmake)
  include(${labels_file})
  _vigil_folders(folders ${PROJECT_SOURCE_DIR})
  list(GET folders -1 last_folder)
  set(plain "")
  foreach(folder IN LISTS folders)
    _vigil_label_discovered_tests(${folder} ${labels_file})
    get_property(tests DIRECTORY ${folder} PROPERTY TESTS)
    if(tests AND folder STREQUAL last_folder)
      message(FATAL_ERROR "${folder}, the last folder ctest reads, registers "
        "plain tests (${tests}), which labels.cmake cannot label")
    endif()
    foreach(test IN LISTS tests)
      vigil_test_labels(labels ${test} ${test})
      string(APPEND plain
        "set_tests_properties([==[${test}]==] PROPERTIES LABELS \"${labels}\")\n")
    endforeach()
  endforeach()
  set(script ${PROJECT_BINARY_DIR}/vigil_plain_test_labels.cmake)
  file(WRITE ${script} "${plain}")
  set_property(DIRECTORY ${last_folder} APPEND PROPERTY TEST_INCLUDE_FILES
               ${script})
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR}
               CALL vigil_label_all_tests)

# Fails when a registered test has not exactly one kind.
add_test(NAME labels.each_test_has_one_kind
  COMMAND ${CMAKE_COMMAND} -DVIGIL_CHECK_LABELS=${PROJECT_BINARY_DIR}
          -DVIGIL_CTEST=${CMAKE_CTEST_COMMAND}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/labels.cmake)
