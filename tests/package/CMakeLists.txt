# Installs Vigil into a scratch prefix and builds a tiny consumer project
# against it with find_package(vigil), then runs the consumer.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_consumer_build ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
add_test(NAME package.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix})
add_test(NAME package.configure_consumer
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -B ${_consumer_build} -G ${CMAKE_GENERATOR}
          -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          # The same instrumentation as the library (sanitizer presets).
          "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
          "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
add_test(NAME package.build_consumer
  COMMAND ${CMAKE_COMMAND} --build ${_consumer_build})
add_test(NAME package.run_consumer COMMAND ${_consumer_build}/consumer)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP vigil_installed)
set_tests_properties(package.configure_consumer PROPERTIES
  FIXTURES_REQUIRED vigil_installed FIXTURES_SETUP consumer_configured)
set_tests_properties(package.build_consumer PROPERTIES
  FIXTURES_REQUIRED consumer_configured FIXTURES_SETUP consumer_built)
set_tests_properties(package.run_consumer PROPERTIES
  FIXTURES_REQUIRED consumer_built PASS_REGULAR_EXPRESSION "consumer: ok")
