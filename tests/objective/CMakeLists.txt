vigil_add_test(objective_test
  autodiff_objective_test.cc
  information_curvature_test.cc
  information_fixture_test.cc
  information_gradient_test.cc
  information_cancel_test.cc
  information_options_test.cc
  information_reference_test.cc
  information_threads_test.cc
  location_index_test.cc
  sensor_footprint_test.cc)
# Replaces malloc and operator new to count allocations: a program of its own.
vigil_add_test(objective_workspace_test information_workspace_test.cc
               ${VIGIL_HEAP_COUNTER})
