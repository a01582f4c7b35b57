# Sources of the constraints part of libvigil: zone geometry and the
# built-in constraints (paper sections IV-A and VI).  Every source in this
# folder is compiled, so a new kind's source needs no entry here.
file(GLOB constraint_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
target_sources(vigil PRIVATE ${constraint_sources})
