vigil_add_test(io_test
  atomic_file_test.cc
  plan_io_test.cc
  render_test.cc
  scenario_loader_test.cc
  scenario_rejection_test.cc
  scenario_security_fields_test.cc)
