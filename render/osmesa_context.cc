// The OSMesa implementation of GlContext (DESIGN.md §4: GL 4.5
// compatibility through llvmpipe, headless, no GPU).
#include <GL/osmesa.h>

#include <array>
#include <cstdlib>
#include <stdexcept>

#include "render/gl_context.h"

namespace tooluse::render {

namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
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
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_)
      throw std::runtime_error("cannot create an OSMesa context (GL 3.0 compatibility)");
    make_current();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override {
    // OSMesa needs a colour buffer to make a context current; drawing goes
    // to framebuffer objects, so one pixel is enough.
    if (!OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw std::runtime_error("cannot make the OSMesa context current");
    }
  }

  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string("OSMesa ") + (renderer ? renderer : "?") + ", GL " +
           (version ? version : "?");
  }

 private:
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
