# Sources of the verify part of libvigil: the independent verifier.  It reads
# constraint parameters only; see docs/verifier.md.  Every source in this
# folder is compiled, so a new kind's measure needs no entry here.
file(GLOB verify_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
target_sources(vigil PRIVATE ${verify_sources})
