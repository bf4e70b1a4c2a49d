#pragma once
// The OpenGL context the painter draws with, behind a small interface: the
// painter renders into its own framebuffer objects and reads them back, so
// a context needs no window and no surface of its own. Today it is OSMesa
// (render/osmesa_context.cc); when Mesa drops OSMesa (25.1), an EGL
// surfaceless context (EGL_MESA_platform_surfaceless + eglMakeCurrent with
// EGL_NO_SURFACE) implements the same two functions and nothing else
// changes.
#include <memory>
#include <string>

namespace tooluse::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread (GL 3.0 or later with
  // the compatibility profile: framebuffer objects and fixed-function
  // drawing). Throws std::runtime_error if it cannot.
  virtual void make_current() = 0;
  // "renderer, GL version", for benchmarks and error messages.
  virtual std::string description() const = 0;
};

// A new OSMesa context (~5-100 ms). Throws std::runtime_error on failure.
std::unique_ptr<GlContext> create_osmesa_context();

// The process's single context, created on first use and current on the
// calling thread when returned. Rendering is single-threaded: call it from
// one thread only.
GlContext& process_context();

}  // namespace tooluse::render
