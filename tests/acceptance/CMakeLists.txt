# Solve()'s contract through the public API: the requirements of the ADMM
# solver that no component test proves.
vigil_add_test(acceptance_test solve_contract_test.cc solver_rules_test.cc)
# Replaces malloc and operator new to count allocations: a program of its own.
vigil_add_test(acceptance_allocation_test allocation_test.cc
               ${VIGIL_HEAP_COUNTER})
