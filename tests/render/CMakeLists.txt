# tests of tooluse::render and of `tooluse render`: geometry without GL,
# pixels through OSMesa read back with libpng, the command's bad input.
tooluse_test(render_tests
  draw_list_test.cc
  view_test.cc
  style_test.cc
  scene_builder_test.cc
  scene_drawing_test.cc
  caption_test.cc
  picture_test.cc
  rgb_array_test.cc
  font_test.cc
  png_writer_test.cc
  painter_test.cc
  osmesa_context_test.cc
  render_command_test.cc
)
target_link_libraries(render_tests PRIVATE render sim)
add_dependencies(render_tests tooluse)
