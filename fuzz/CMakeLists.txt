# libFuzzer targets (clang only): configure with the `fuzz` preset, which
# compiles the whole library with -fsanitize=fuzzer-no-link,address,undefined
# so that the parsers' coverage guides the fuzzer.  See docs/robustness.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VIGIL_BUILD_FUZZERS needs clang++ "
                      "(cmake --preset fuzz)")
endif()

# vigil_add_fuzzer(NAME source) links one libFuzzer program.
function(vigil_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE vigil::vigil yaml-cpp vigil_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

vigil_add_fuzzer(fuzz_scenario scenario_fuzzer.cc)
vigil_add_fuzzer(fuzz_plan plan_fuzzer.cc)
target_link_libraries(fuzz_plan PRIVATE nlohmann_json::nlohmann_json)
vigil_add_fuzzer(fuzz_solver_options solver_options_fuzzer.cc)

# Writes seed plans (a program, not a fuzzer).
add_executable(fuzz_seed_plans seed_plans.cc)
target_link_libraries(fuzz_seed_plans PRIVATE vigil::vigil vigil_warnings)

# Seed corpora, built from the shipped scenarios and from plan files
# written by the library (not committed): fuzz/make_corpus.sh.
add_custom_target(fuzz_corpus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.sh
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/corpus
          $<TARGET_FILE:fuzz_seed_plans>
  DEPENDS fuzz_seed_plans
  COMMENT "Seed corpora in ${CMAKE_CURRENT_BINARY_DIR}/corpus")
