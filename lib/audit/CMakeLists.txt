# Security audit: observation gaps, reach sets, shortest detours, and the
# reach-set constraint.
target_sources(vigil PRIVATE
  audit_plan.cc
  audit_report.cc
  detour_kernel.cc
  observation_schedule.cc
  reach_set_constraint.cc
  scheduled_reach_sets.cc
  shortest_detour.cc)
