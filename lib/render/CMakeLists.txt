# Sources of the render part of libvigil: SVG figures of plans.
target_sources(vigil PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/axis_ticks.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/colormap.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/heat_field.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/label_layout.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/reach_ellipse.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/render_svg.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/svg_writer.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/zone_outline.cc)
