# Secure-by-schedule planning: meeting choice, SecureSolve, and the
# `vigil audit` / `solve --secure` / `render --audit` commands.
vigil_add_test(security_test free_space_test.cc meeting_choice_test.cc
  scenario_reach_test.cc
  secure_solve_test.cc)
vigil_add_test(secure_shipped_test secure_shipped_test.cc)
vigil_add_test(secure_survey_test secure_survey_test.cc)
# Replaces malloc and operator new to count allocations: a program of its own.
vigil_add_test(meeting_allocation_test meeting_allocation_test.cc
               ${VIGIL_HEAP_COUNTER})
if(NOT TARGET vigil_cli)
  return()
endif()
vigil_add_test(security_cli_test security_cli_test.cc)
target_compile_definitions(security_cli_test PRIVATE
  VIGIL_CLI="$<TARGET_FILE:vigil_cli>")
add_dependencies(security_cli_test vigil_cli)
