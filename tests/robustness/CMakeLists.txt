# Robustness: hostile and degenerate input, determinism, the
# memory estimate and the infeasibility confusion matrix.  See
# docs/robustness.md.
vigil_add_test(fuzz_regressions_test fuzz_regressions_test.cc)
target_compile_definitions(fuzz_regressions_test PRIVATE
  VIGIL_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/fuzz/regressions")

vigil_add_test(edge_cases_test edge_cases_test.cc plan_number_overflow_test.cc)
vigil_add_test(non_finite_input_test non_finite_input_test.cc)

vigil_add_test(determinism_test determinism_test.cc)
if(TARGET vigil_cli)
  target_compile_definitions(determinism_test PRIVATE
    VIGIL_CLI="$<TARGET_FILE:vigil_cli>")
  add_dependencies(determinism_test vigil_cli)
endif()
target_link_libraries(fuzz_regressions_test PRIVATE yaml-cpp)
target_link_libraries(non_finite_input_test PRIVATE yaml-cpp)

vigil_add_test(memory_estimate_test memory_estimate_test.cc)

vigil_add_test(infeasibility_matrix_test infeasibility_matrix_test.cc)
target_link_libraries(infeasibility_matrix_test PRIVATE yaml-cpp)

vigil_add_test(infeasibility_detector_test infeasibility_detector_test.cc)

vigil_add_test(adversarial_harness_test adversarial_harness_test.cc)
target_link_libraries(adversarial_harness_test PRIVATE yaml-cpp)
