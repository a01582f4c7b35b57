# Sources of the io part of libvigil: scenario loader, plan files, output.
target_sources(vigil PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/input_file.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/json_text.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/plan.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/plan_csv.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/plan_json.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/printable_text.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_loader.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/solver_options_fields.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/yaml_field.cc)
