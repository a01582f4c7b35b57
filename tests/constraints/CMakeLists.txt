vigil_add_test(constraints_test
  broad_phase_cancel_test.cc
  constraint_checks_test.cc
  constraint_spec_test.cc
  constructor_test.cc
  convex_zone_test.cc
  custom_constraint_test.cc
  jacobian_test.cc
  projection_test.cc
  separation_broad_phase_test.cc
  waypoint_broad_phase_test.cc
  zone_broad_phase_test.cc
  zone_depth_test.cc)
# Replaces malloc and operator new to count allocations: a program of its own.
vigil_add_test(constraints_allocation_test allocation_test.cc
               ${VIGIL_HEAP_COUNTER})
