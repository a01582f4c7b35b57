# lib/common: the parallel loop and its worker pool.  Counts allocations, so
# a program of its own.
vigil_add_test(common_test parallel_for_test.cc ${VIGIL_HEAP_COUNTER})
