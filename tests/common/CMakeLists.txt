# lib/common: the parallel loop and its worker pool.  Counts allocations, so
# a program of its own.
vigil_add_test(common_test parallel_for_test.cc ${VIGIL_HEAP_COUNTER})
# Shortest paths on small dense graphs, dot products and norms.
vigil_add_test(common_unit_test shortest_paths_test.cc)
