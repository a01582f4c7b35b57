# Tests that run the built `vigil` command.
if(NOT TARGET vigil_cli)
  return()
endif()
vigil_add_test(cli_test cli_test.cc)
target_compile_definitions(cli_test PRIVATE VIGIL_CLI="$<TARGET_FILE:vigil_cli>")
add_dependencies(cli_test vigil_cli)
vigil_add_test(progress_line_test progress_line_test.cc
               ${PROJECT_SOURCE_DIR}/tools/vigil/progress_line.cc)
target_include_directories(progress_line_test PRIVATE
                           ${PROJECT_SOURCE_DIR}/tools/vigil)
