# Sources of the model part of libvigil.
target_sources(vigil PRIVATE problem.cc version.cc)
