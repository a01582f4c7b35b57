# Every C++ and Python code block of docs/*.md is compiled and run
# (doc_blocks.py): one program per page, "doc.<page>.cpp" and
# "doc.<page>.python".  A page's C++ may assume a setup,
# <page>.setup.cc here.  Shell, YAML and JSON blocks are not run.
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "no Python 3: the docs/ code blocks are not tested")
  return()
endif()
set(_doc_blocks ${CMAKE_CURRENT_SOURCE_DIR}/doc_blocks.py)
file(GLOB _doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${_doc_pages} ${_doc_blocks})
foreach(page IN LISTS _doc_pages)
  get_filename_component(name ${page} NAME_WE)
  string(MAKE_C_IDENTIFIER ${name} target)
  set(setup ${CMAKE_CURRENT_SOURCE_DIR}/${name}.setup.cc)
  if(EXISTS ${setup})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${setup})
  else()
    set(setup "")
  endif()
  set(program ${CMAKE_CURRENT_BINARY_DIR}/doc_${target}.cc)
  file(REMOVE ${program})
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" ${_doc_blocks} cpp ${page} ${program}
            ${setup}
    RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "doc_blocks.py failed on ${page}")
  endif()
  if(EXISTS ${program})
    add_executable(doc_${target} ${program})
    target_link_libraries(doc_${target} PRIVATE vigil::vigil vigil_warnings)
    add_test(NAME doc.${name}.cpp COMMAND doc_${target})
  endif()
  file(STRINGS ${page} python_fences REGEX "^```python")
  if(python_fences AND VIGIL_BUILD_PYTHON)
    add_test(NAME doc.${name}.python
             COMMAND "${Python3_EXECUTABLE}" ${_doc_blocks} python ${page})
    set_tests_properties(doc.${name}.python PROPERTIES
      ENVIRONMENT "PYTHONPATH=${VIGIL_PYTHON_PATH};MPLBACKEND=Agg")
  endif()
endforeach()
