# tooluse::render — scene -> draw list (pure) -> OSMesa -> PNG.
# OSMesa exports the GL entry points itself: never also link OpenGL::GL
# (docs/architecture.md §3), two GL libraries in one process fight over dispatch.
# Nor is libOSMesa linked: render/osmesa_context.cc opens it with dlopen
# when the first context is made (render/gl_api.h says why), by the soname
# found here. Only its headers are used at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
find_library(OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
# libOSMesa.so is a link to libOSMesa.so.<soname version>.<minor>.<patch>.
file(REAL_PATH "${OSMESA_LIBRARY}" osmesa_real)
get_filename_component(osmesa_file "${osmesa_real}" NAME)
if(NOT osmesa_file MATCHES "^(libOSMesa\\.so\\.[0-9]+)")
  message(FATAL_ERROR "cannot tell the soname of ${OSMESA_LIBRARY} (${osmesa_file}): "
                      "expected libOSMesa.so.N...")
endif()
set(TOOLUSE_OSMESA_LIBRARY "${CMAKE_MATCH_1}")
message(STATUS "OSMesa, loaded at run time: ${TOOLUSE_OSMESA_LIBRARY}")
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

add_library(render STATIC
  draw_list.cc
  view.cc
  style.cc
  background.cc
  scene_builder.cc
  scene_drawing.cc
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
target_link_libraries(render PUBLIC sim core PRIVATE PNG::PNG Freetype::Freetype ${CMAKE_DL_LIBS})
# gl_api.h includes the GL headers, so they are public (they are system
# headers on Debian: mesa-common-dev, which libosmesa6-dev depends on).
target_include_directories(render PUBLIC ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(render PRIVATE TOOLUSE_OSMESA_LIBRARY="${TOOLUSE_OSMESA_LIBRARY}")
