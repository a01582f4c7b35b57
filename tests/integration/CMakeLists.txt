# Solve()'s contract through the public API, end to end: the progress log,
# the summary, callbacks, warm starts, polishing, infeasibility verdicts,
# threads and option validation, each checked by the verifier.
vigil_add_test(solve_contract_test solve_contract_test.cc
               problem_isolation_test.cc)
