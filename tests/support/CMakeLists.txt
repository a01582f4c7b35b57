# The allocation counter itself must see every kind of allocation the
# "allocates nothing" tests rely on it for: a program of its own.
vigil_add_test(heap_counter_test heap_counter_test.cc ${VIGIL_HEAP_COUNTER})
