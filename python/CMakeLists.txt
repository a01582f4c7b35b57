# The `vigil` Python package: vigil/__init__.py over the extension module
# vigil._vigil.  The build tree holds a ready package in
# ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH for the tests); `cmake --install`
# puts it in <prefix>/${VIGIL_PYTHON_INSTALL_DIR}.
pybind11_add_module(vigil_python MODULE NO_EXTRAS  # no LTO: a faster build
  src/module.cc
  src/bind_geometry.cc
  src/bind_problem.cc
  src/bind_solver.cc
  src/bind_files.cc
  src/bind_analysis.cc
  src/python_objective.cc
  src/scenario_error.cc
  src/trajectory_array.cc)
target_link_libraries(vigil_python PRIVATE vigil::vigil vigil_warnings)
set(_package_dir ${CMAKE_CURRENT_BINARY_DIR}/vigil)
set_target_properties(vigil_python PROPERTIES
  OUTPUT_NAME _vigil
  LIBRARY_OUTPUT_DIRECTORY ${_package_dir})

set(_package_files __init__.py __init__.pyi py.typed)
foreach(file IN LISTS _package_files)
  configure_file(vigil/${file} ${_package_dir}/${file} COPYONLY)
endforeach()
set(VIGIL_PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL
    "Folder that holds the built vigil package")

install(TARGETS vigil_python
  LIBRARY DESTINATION ${VIGIL_PYTHON_INSTALL_DIR}/vigil COMPONENT python)
list(TRANSFORM _package_files PREPEND vigil/)
install(FILES ${_package_files}
  DESTINATION ${VIGIL_PYTHON_INSTALL_DIR}/vigil COMPONENT python)
