# tooluse::render — scene -> draw list (pure) -> OSMesa -> PNG.
# OSMesa exports the GL entry points itself: never also link OpenGL::GL
# (DESIGN.md §3), two GL libraries in one process fight over dispatch.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

add_library(render STATIC
  draw_list.cc
  view.cc
  style.cc
  scene_builder.cc
  caption.cc
  picture.cc
  osmesa_context.cc
  font.cc
  painter.cc
  png_writer.cc
  png_reader.cc
  rgb_array.cc
)
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(render PUBLIC sim core PRIVATE PNG::PNG PkgConfig::OSMESA Freetype::Freetype)
