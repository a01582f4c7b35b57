# The verifier's geometry kernels (no constraint classes needed) and the
# verifier end to end on hand-made problems.
vigil_add_test(verify_geometry_test
  segment_distance_test.cc separation_sweep_test.cc zone_penetration_test.cc)
vigil_add_test(verifier_test verifier_test.cc seed_fixture_test.cc
  zone_measure_test.cc verify_unless_stopped_test.cc)
