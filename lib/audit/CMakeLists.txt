# Security audit: observation gaps, reach sets, shortest detours.
target_sources(vigil PRIVATE)
