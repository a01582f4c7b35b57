# The security audit: exact shortest detours, the audit, the reach-set
# constraint and its verifier measure.
vigil_add_test(audit_geometry_test shortest_detour_test.cc)
vigil_add_test(audit_test audit_plan_test.cc)
vigil_add_test(reach_set_constraint_test reach_set_constraint_test.cc)
vigil_add_test(reach_solve_test reach_solve_test.cc)
# Replaces malloc and operator new to count allocations: a program of its own.
vigil_add_test(reach_allocation_test reach_allocation_test.cc
               ${VIGIL_HEAP_COUNTER})
