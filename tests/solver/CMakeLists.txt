vigil_add_test(solver_unit_test sparse_assembly_test.cc reachability_test.cc
               initial_repair_test.cc
               q_step_test.cc levenberg_marquardt_damping_test.cc
               quasi_newton_correction_test.cc safeguarded_penalty_test.cc
               penalty_rule_test.cc solver_rules_test.cc
               schedule_restart_test.cc state_carry_test.cc)
# Replaces malloc and operator new to count allocations: a program of its own.
vigil_add_test(solver_allocation_test allocation_test.cc ${VIGIL_HEAP_COUNTER})
vigil_add_test(solver_behaviour_test solver_behaviour_test.cc
               infeasibility_test.cc)
vigil_add_test(solver_lifecycle_test solver_lifecycle_test.cc state_extension_test.cc
               state_chain_test.cc
               warm_start_test.cc)
vigil_add_test(solver_outer_test outer_invariance_test.cc safeguarded_scaling_test.cc
               outer_cases_test.cc)
vigil_add_test(solver_paper_test paper_experiments_test.cc)
vigil_add_test(solver_scaling_test scaling_test.cc)
vigil_add_test(solver_quality_test quality_guard_test.cc)
vigil_add_test(solver_stop_test stop_condition_test.cc stop_phases_test.cc
               phase_times_test.cc)
vigil_add_test(symbolic_cache_test symbolic_cache_test.cc)
vigil_add_test(stop_in_setup_test stop_in_setup_test.cc)
vigil_add_test(sparse_cholesky_test sparse_cholesky_test.cc)
target_link_libraries(sparse_cholesky_test PRIVATE CHOLMOD::CHOLMOD)
