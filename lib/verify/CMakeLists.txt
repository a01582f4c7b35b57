# Sources of the verify part of libvigil: the independent verifier.  It reads
# constraint parameters only; see docs/verifier.md.
target_sources(vigil PRIVATE
  measure_bounds.cc
  measure_by_projection.cc
  measure_context.cc
  measure_fixed_travel.cc
  measure_reach.cc
  measure_separation.cc
  measure_visits.cc
  measure_zone.cc
  segment_distance.cc
  segment_grid.cc
  separation_sweep.cc
  verification_report.cc
  verify.cc
  zone_penetration.cc)
