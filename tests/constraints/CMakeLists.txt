vigil_add_test(constraints_test
  convex_zone_test.cc
  custom_constraint_test.cc
  jacobian_test.cc
  projection_test.cc
  separation_broad_phase_test.cc
  zone_depth_test.cc)
