# Acceptance audit of issue 3 (the ADMM solver): the requirements that no
# other test proved (see /work/notes/issue3_audit.md).
vigil_add_test(acceptance_test solve_contract_test.cc solver_rules_test.cc)
# Replaces malloc and operator new to count allocations: a program of its own.
vigil_add_test(acceptance_allocation_test allocation_test.cc
               ${VIGIL_HEAP_COUNTER})
