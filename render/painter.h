#pragma once
// The second stage of the renderer (MuJoCo's mjr_render): a draw list into
// pixels with OpenGL, off screen, into a framebuffer object read back as RGBA.
//
// Measured with llvmpipe (docs/architecture.md §4) before choosing how to anti-alias:
// at 800x800, 2x2 supersampling with a GL blit to downsample cost ~18 ms
// for the blit alone and 4x MSAA ~20 ms, against a 10 ms budget per frame
// including PNG. So edges are anti-aliased geometrically, as vector
// renderers do (NanoVG's "fringes"): every outline gets a strip, `antialias`
// pixels wide, whose opacity falls from the shape's to zero across the true
// edge, and the frame is drawn once, at its final size.
//
// Opaque shapes go into one batch drawn in a single call, in list order
// (GL keeps primitive order), text included: glyphs live in one atlas
// texture whose corner texel is solid, so untextured shapes sample it.
// A translucent shape (ghosts, halos) is drawn on its own through the
// stencil, each pixel at most once, so its overlapping pieces (segments,
// round joins) do not darken where they overlap.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "render/draw_list.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/style.h"
#include "render/view.h"

namespace tooluse::render {

class Painter {
 public:
  // Draws with `context` (kept by reference; must outlive the painter) and
  // the style's font and anti-aliasing. Throws core::InputError if the font
  // cannot be loaded, std::runtime_error on a GL failure.
  Painter(GlContext& context, const Style& style);
  ~Painter();
  Painter(const Painter&) = delete;
  Painter& operator=(const Painter&) = delete;

  // The framebuffer is kept between calls of the same size, so a sequence
  // of frames pays for it once.
  Image paint(const DrawList& list, const View& view);

  struct Vertex {
    float x, y;  // world units
    float u, v;  // atlas texture coordinates
    std::uint8_t r, g, b, a;
  };

 private:
  struct Slot {  // a glyph's place in the atlas, texels
    int x = 0;
    int y = 0;
  };
  void prepare_target(int width, int height);
  void release_target();
  void tessellate(const Shape& shape, double pixels_per_unit, std::vector<Vertex>& out);
  void add_text(const Text& text, const View& view, std::vector<Vertex>& out);
  const Slot& place_glyph(char32_t c, int pixels, const Glyph& glyph);
  void reset_atlas();
  void draw(const std::vector<Vertex>& vertices);
  void flush();

  GlContext& context_;
  const GlApi& gl_;  // the context's
  Style style_;
  Font font_;
  int width_ = 0;  // of the target prepared
  int height_ = 0;
  unsigned fbo_ = 0;
  unsigned colour_ = 0;
  unsigned stencil_ = 0;
  unsigned atlas_ = 0;
  int shelf_x_ = 0;  // atlas packing: the current shelf's free column,
  int shelf_y_ = 0;  // its top row
  int shelf_h_ = 0;  // and its height
  std::map<std::pair<char32_t, int>, Slot> slots_;
  std::vector<Vertex> batch_;     // opaque shapes waiting for one draw call
  std::vector<Vertex> single_;    // scratch: one translucent shape
  std::vector<Vertex> interior_;  // scratch: one shape's inside
  std::vector<Vertex> fringes_;   // and its anti-aliasing strips
  int stencil_ref_ = 0;           // the last stencil value used in this frame
};

}  // namespace tooluse::render
