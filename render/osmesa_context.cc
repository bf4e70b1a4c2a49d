// The OSMesa implementation of GlContext (docs/architecture.md §4: a GL
// compatibility profile through llvmpipe, headless, no GPU). libOSMesa is opened
// with dlopen when the first context is made (render/gl_api.h says why);
// the program is not linked against it.
#include "render/gl_context.h"  // first: render/gl_api.h includes the GL headers

#include "core/error.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>
#include <cstdlib>
#include <stdexcept>
#include <string>

#ifndef TOOLUSE_OSMESA_LIBRARY
#error "TOOLUSE_OSMESA_LIBRARY (the soname of libOSMesa) is set by render/CMakeLists.txt"
#endif

namespace tooluse::render {

namespace {

// The library's entry points, resolved once per process. The library stays
// loaded until exit: llvmpipe keeps threads and caches that do not survive
// an unload.
struct OsmesaLibrary {
  decltype(&::OSMesaCreateContextAttribs) create = nullptr;
  decltype(&::OSMesaDestroyContext) destroy = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  GlApi gl;

  OsmesaLibrary() {
    void* handle = dlopen(TOOLUSE_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      // Not a bug but the machine's set-up: an error of the user's kind.
      throw core::InputError(std::string("cannot load ") + TOOLUSE_OSMESA_LIBRARY +
                               ", which rendering needs (" + (why ? why : "no reason given") +
                               "); install it with: apt-get install libosmesa6");
    }
    auto symbol = [handle](const char* name) {
      void* f = dlsym(handle, name);
      if (!f) {
        dlclose(handle);  // a later context tries again from the start
        throw core::InputError(std::string(TOOLUSE_OSMESA_LIBRARY) + " has no " + name +
                                 ": not the OSMesa this program was built for");
      }
      return f;
    };
    create = reinterpret_cast<decltype(create)>(symbol("OSMesaCreateContextAttribs"));
    destroy = reinterpret_cast<decltype(destroy)>(symbol("OSMesaDestroyContext"));
    make_current = reinterpret_cast<decltype(make_current)>(symbol("OSMesaMakeCurrent"));
    // libOSMesa exports every GL function the painter uses (GL 3.0 included).
#define TOOLUSE_GL_LOAD(name) \
  gl.name = reinterpret_cast<decltype(gl.name)>(symbol("gl" #name));
    TOOLUSE_GL_FUNCTIONS(TOOLUSE_GL_LOAD)
#undef TOOLUSE_GL_LOAD
  }
};

const OsmesaLibrary& osmesa() {
  // Thread-safe initialisation; if loading throws, the next call tries again.
  static const OsmesaLibrary library;
  return library;
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() : library_(osmesa()) {
    // llvmpipe rasterizes with worker threads unless LP_NUM_THREADS says
    // otherwise (read when the context is made). For frames this small the
    // hand-offs cost more than they gain on a busy 2-core machine: an
    // 800x800 frame with PNG took 20 ms wall with threads, 9.6 ms without
    // (docs/benchmarks.md). A user's own setting wins.
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    // No depth buffer; the stencil of the default framebuffer is unused
    // (the painter's framebuffer objects have their own), so none either.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              0,
                              0};
    context_ = library_.create(attributes, nullptr);
    if (!context_)
      throw std::runtime_error("cannot create an OSMesa context (GL 3.0 compatibility)");
    make_current();
  }
  ~OsmesaContext() override { library_.destroy(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override {
    // OSMesa needs a colour buffer to make a context current; drawing goes
    // to framebuffer objects, so one pixel is enough.
    if (!library_.make_current(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw std::runtime_error("cannot make the OSMesa context current");
    }
  }

  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(gl().GetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(gl().GetString(GL_VERSION));
    return std::string("OSMesa ") + (renderer ? renderer : "?") + ", GL " +
           (version ? version : "?");
  }

  const GlApi& gl() const override { return library_.gl; }

 private:
  const OsmesaLibrary& library_;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> pixel_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsmesaContext>(); }

GlContext& process_context() {
  // Created once (function-local static: thread-safe initialisation) and
  // kept until exit, as OSMesa contexts are costly to make.
  static std::unique_ptr<GlContext> context = create_osmesa_context();
  context->make_current();
  return *context;
}

}  // namespace tooluse::render
