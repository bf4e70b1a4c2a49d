#pragma once
// The OpenGL context the painter draws with, behind a small interface: the
// painter renders into its own framebuffer objects and reads them back, so
// a context needs no window and no surface of its own. Today it is OSMesa
// (render/osmesa_context.cc); when Mesa drops OSMesa (25.1), an EGL
// surfaceless context (EGL_MESA_platform_surfaceless + eglMakeCurrent with
// EGL_NO_SURFACE) implements the same three functions (its GL entry points
// from eglGetProcAddress) and nothing else changes.
//
// The context also hands out the GL entry points (render/gl_api.h): OSMesa's
// library is loaded when the first context is made, not when the program
// starts, so that processes which never render do not pay for it.
#include <memory>
#include <string>

#include "render/gl_api.h"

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
  // The GL functions to draw with while this context is current.
  virtual const GlApi& gl() const = 0;
};

// A new OSMesa context (~5-100 ms; the first also loads libOSMesa). Throws
// core::InputError when the library cannot be loaded (naming it and the
// package to install), std::runtime_error when the context fails.
std::unique_ptr<GlContext> create_osmesa_context();

// The process's single context, created on first use and current on the
// calling thread when returned. Rendering is single-threaded: call it from
// one thread only.
GlContext& process_context();

}  // namespace tooluse::render
