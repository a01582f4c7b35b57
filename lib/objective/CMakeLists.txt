# Sources of the objective part of libvigil.
target_sources(vigil PRIVATE
  information_filter.cc
  information_objective.cc
  information_options.cc
  location_index.cc)
