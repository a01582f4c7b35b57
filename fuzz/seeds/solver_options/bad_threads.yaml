num_threads: -1
