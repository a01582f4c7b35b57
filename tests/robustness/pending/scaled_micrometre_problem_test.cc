// Reproducer for finding R5 (/work/notes/findings.md, R7): the two-agent
// problem of edge_cases_test's ScaledCoordinates, scaled by 1e-6 with its
// metre-valued options, does not converge (MAX_ITERATIONS: max_rho = 1e8 is
// 1e-4 in unit-scale terms, too weak against the objective; travel stays
// violated by ~10 x max_step).  It is no longer reported INFEASIBLE
// (edge_cases_test ScaledCoordinatesNoFalseAlarm, since the unit-free
// detector).  The translated case (1e6 m from the origin) converges since
// the solver of 15:30 and is in TinyToHuge.  To check the 1e-6 case, add
// `std::pair{1e-6, 0.0}` to the TinyToHuge values in edge_cases_test.cc.
