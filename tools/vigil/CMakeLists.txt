# `vigil`: solve, verify, audit and render scenarios from the command line.
add_executable(vigil_cli
  audit_command.cc
  command_clock.cc
  command_files.cc
  command_guard.cc
  generate_command.cc
  main.cc
  option_checks.cc
  plan_figure.cc
  progress_line.cc
  render_command.cc
  solve_command.cc
  stop_signal.cc
  verify_command.cc)
set_target_properties(vigil_cli PROPERTIES OUTPUT_NAME vigil)
target_link_libraries(vigil_cli PRIVATE vigil::vigil vigil_warnings)
install(TARGETS vigil_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The library's internal text helpers (io/printable_text.h).
target_include_directories(vigil_cli PRIVATE ${PROJECT_SOURCE_DIR}/lib)
