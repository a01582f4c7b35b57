# Secure-by-schedule planning: audit a scenario's plan, add meetings that
# split insecure observation gaps, re-solve.
target_sources(vigil PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/audit_scenario.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/free_space.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/meeting_choice.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/secure_solve.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/secure_solve_summary.cc)
