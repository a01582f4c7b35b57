// Reproducer for finding R5 (/work/notes/findings.md): the two-agent
// problem of edge_cases_test's ScaledCoordinates converges at the origin
// but not when every coordinate is shifted by 1e6 m (MAX_ITERATIONS, travel
// violated by ~4e-4 m), and scaled by 1e-6 (its metre-valued options too)
// it ends INFEASIBLE after 150 iterations.  To run them, re-add
// `std::pair{1.0, 1e6}` and `std::pair{1e-6, 0.0}` to the
// TinyToHuge values in edge_cases_test.cc.
