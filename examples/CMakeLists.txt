# Example programs (built in CI; plan_with_custom_terms also runs as a test).
add_executable(plan_with_custom_terms plan_with_custom_terms.cc)
target_link_libraries(plan_with_custom_terms PRIVATE vigil::vigil vigil_warnings)
if(VIGIL_BUILD_TESTS)
  add_test(NAME example.plan_with_custom_terms COMMAND plan_with_custom_terms)
  set_tests_properties(example.plan_with_custom_terms PROPERTIES
    PASS_REGULAR_EXPRESSION "feasible: yes")
endif()
