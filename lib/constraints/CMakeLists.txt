# Sources of the constraints part of libvigil: zone geometry and the
# built-in constraints (paper sections IV-A and VI).
target_sources(vigil PRIVATE
  bounds_constraint.cc
  constraint_checks.cc
  constraint_spec.cc
  convex_zone.cc
  meeting_constraint.cc
  separation_constraint.cc
  travel_bound_constraint.cc
  union_constraint.cc
  waypoint_constraint.cc
  zone_bounding_box.cc
  zone_constraint.cc
  zone_depth.cc)
