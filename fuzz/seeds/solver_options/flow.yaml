{max_iterations: 300, min_rho: 10, max_rho: 1}
