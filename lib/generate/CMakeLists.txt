# Sources of the scenario generator part of libvigil.
target_sources(vigil PRIVATE scenario_generator.cc)
