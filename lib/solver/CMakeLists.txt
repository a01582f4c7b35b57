# Sources of the solver part of libvigil (ADMM planner, paper section IV).
# CHOLMOD is linked PRIVATE to vigil by the top-level CMakeLists.txt.
target_sources(vigil PRIVATE
  admm.cc
  admm_safeguarded.cc
  admm_carry.cc
  admm_constraints.cc
  admm_state.cc
  infeasibility_detector.cc
  initial_repair.cc
  iterate_guard.cc
  levenberg_marquardt_damping.cc
  normal_matrix.cc
  penalty.cc
  polish.cc
  q_step.cc
  quasi_newton_correction.cc
  reachability.cc
  residuals.cc
  safeguarded_penalty.cc
  schedule_restart.cc
  solver.cc
  solver_options.cc
  solver_summary.cc
  sparse_cholesky.cc
  stacked_jacobian.cc
  state_layout.cc
  stop_condition.cc
  structure_builder.cc
  variable_layout.cc)
