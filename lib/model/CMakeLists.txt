# Sources of the model part of libvigil.
target_sources(vigil PRIVATE memory_estimate.cc problem.cc version.cc)
