#include "render/painter.h"

// The GL functions are the context's (render/gl_api.h): the program is not
// linked against a GL library.
#include "render/gl_api.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tooluse::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kAtlasSize = 1024;      // texels per side, 1 MB of coverage
constexpr int kSolid = 4;             // the atlas's top-left kSolid x kSolid texels are opaque
constexpr int kMaxGlyphPixels = 256;  // larger text (a tiny --view) is left out

void check_gl(const GlApi& gl, const char* where) {
  const GLenum e = gl.GetError();
  if (e != GL_NO_ERROR) {
    char text[96];
    std::snprintf(text, sizeof text, "OpenGL error 0x%04x in %s", e, where);
    throw std::runtime_error(text);
  }
}

// Segments for a circle of `radius_px` pixels: a chord strays from the arc
// by less than a tenth of a pixel.
int circle_segments(double radius_px) {
  const double n = kPi / std::acos(std::max(-1.0, 1.0 - 0.1 / std::max(radius_px, 0.1)));
  return std::clamp(static_cast<int>(std::ceil(n)), 8, 512);
}

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

bool inside_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
}

// Ear clipping of a simple polygon (either winding) into triangles; a
// self-intersecting one falls back to a fan for what remains.
std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Vec2>& p) {
  std::vector<std::array<std::size_t, 3>> out;
  std::vector<std::size_t> ring(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) ring[i] = i;
  if (signed_area(p) < 0) std::reverse(ring.begin(), ring.end());  // counter-clockwise
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
      const std::size_t a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k],
                        c = ring[(k + 1) % ring.size()];
      if (cross(p[b] - p[a], p[c] - p[b]) <= 0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (std::size_t q : ring) {
        if (q != a && q != b && q != c && inside_triangle(p[q], p[a], p[b], p[c])) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) break;
  }
  for (std::size_t k = 1; k + 1 < ring.size(); ++k) out.push_back({ring[0], ring[k], ring[k + 1]});
  return out;
}

// Emits triangles of one colour whose vertices carry a coverage in [0, 1]
// (multiplied into the alpha): the interior first, then the fringes, so
// that drawn through the stencil (each pixel once) a translucent shape's
// interior wins over its own fringes.
using Vertex = Painter::Vertex;

class Mesher {
 public:
  Mesher(const Rgba& c, double fringe, std::vector<Vertex>& interior, std::vector<Vertex>& fringes)
      : fringe_(fringe), interior_(interior), fringes_(fringes) {
    auto byte = [](float v) {
      return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
    };
    r_ = byte(c.r);
    g_ = byte(c.g);
    b_ = byte(c.b);
    alpha_ = std::clamp(c.a, 0.0f, 1.0f);
  }

  void disc(Vec2 c, double r, double pixels_per_unit) {
    const double f = fringe_;
    const double r_in = std::max(0.0, r - f / 2);
    const float a_in = coverage(r);
    const double r_out = r + f / 2;
    const int n = circle_segments(r_out * pixels_per_unit);
    Vec2 in0{c.x + r_in, c.y}, out0{c.x + r_out, c.y};
    for (int k = 1; k <= n; ++k) {
      const double t = 2 * kPi * k / n;
      const Vec2 u{std::cos(t), std::sin(t)};
      const Vec2 in1 = c + r_in * u, out1 = c + r_out * u;
      if (r_in > 0) tri(interior_, c, a_in, in0, a_in, in1, a_in);
      if (f > 0) quad(fringes_, in0, a_in, in1, a_in, out1, 0, out0, 0);
      in0 = in1;
      out0 = out1;
    }
  }

  void segment(Vec2 a, Vec2 b, double half_width) {
    const Vec2 d = b - a;
    const double len = std::sqrt(squared_norm(d));
    if (len == 0) return;
    const Vec2 n{-d.y / len, d.x / len};
    const double f = fringe_;
    const double w_in = std::max(0.0, half_width - f / 2);
    const float a_in = coverage(half_width);
    const double w_out = half_width + f / 2;
    if (w_in > 0) {
      quad(interior_, a + w_in * n, a_in, b + w_in * n, a_in, b - w_in * n, a_in, a - w_in * n,
           a_in);
    }
    if (f > 0) {
      quad(fringes_, a + w_in * n, a_in, b + w_in * n, a_in, b + w_out * n, 0, a + w_out * n, 0);
      quad(fringes_, a - w_in * n, a_in, b - w_in * n, a_in, b - w_out * n, 0, a - w_out * n, 0);
    }
  }

  void polygon(const std::vector<Vec2>& p) {
    if (p.size() < 3) return;
    for (const auto& t : triangulate(p)) tri(interior_, p[t[0]], 1, p[t[1]], 1, p[t[2]], 1);
    if (fringe_ <= 0) return;
    // Each edge fades out across itself, outwards.
    const double side = signed_area(p) >= 0 ? 1 : -1;
    const double h = fringe_ / 2;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()];
      const Vec2 d = b - a;
      const double len = std::sqrt(squared_norm(d));
      if (len == 0) continue;
      const Vec2 out{side * d.y / len, -side * d.x / len};
      quad(fringes_, a - h * out, 1, b - h * out, 1, b + h * out, 0, a + h * out, 0);
    }
  }

 private:
  // The opacity of the middle of a stroke (or disc) of half width `half`:
  // thinner than the fringe, it covers only part of a pixel.
  float coverage(double half) const {
    return fringe_ > 0 ? static_cast<float>(std::min(1.0, 2 * half / fringe_)) : 1.0f;
  }
  Vertex vertex(Vec2 p, float cover) const {
    const float u = static_cast<float>(kSolid / 2) / kAtlasSize;
    return {static_cast<float>(p.x),
            static_cast<float>(p.y),
            u,
            u,
            r_,
            g_,
            b_,
            static_cast<std::uint8_t>(std::lround(alpha_ * cover * 255))};
  }
  void tri(std::vector<Vertex>& out, Vec2 p0, float a0, Vec2 p1, float a1, Vec2 p2, float a2) {
    out.push_back(vertex(p0, a0));
    out.push_back(vertex(p1, a1));
    out.push_back(vertex(p2, a2));
  }
  void quad(std::vector<Vertex>& out, Vec2 p0, float a0, Vec2 p1, float a1, Vec2 p2, float a2,
            Vec2 p3, float a3) {
    tri(out, p0, a0, p1, a1, p2, a2);
    tri(out, p0, a0, p2, a2, p3, a3);
  }

  double fringe_;  // world units
  std::vector<Vertex>& interior_;
  std::vector<Vertex>& fringes_;
  std::uint8_t r_ = 0, g_ = 0, b_ = 0;
  float alpha_ = 1;
};

bool opaque(const Shape& s) {
  return std::visit(
      [](const auto& g) {
        using T = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<T, Polygon>) return g.fill.a >= 1;
        if constexpr (std::is_same_v<T, Circle>) return g.fill.a >= 1;
        if constexpr (std::is_same_v<T, Polyline>) return g.colour.a >= 1;
        if constexpr (std::is_same_v<T, Text>) return true;  // glyphs do not overlap: batch them
      },
      s.geometry);
}

}  // namespace

Painter::Painter(GlContext& context, const Style& style)
    : context_(context), gl_(context.gl()), style_(style), font_(style.font) {
  context_.make_current();
  gl_.GenTextures(1, &atlas_);
  gl_.BindTexture(GL_TEXTURE_2D, atlas_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const std::vector<std::uint8_t> zeros(static_cast<std::size_t>(kAtlasSize) * kAtlasSize, 0);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, kAtlasSize, kAtlasSize, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
               zeros.data());
  reset_atlas();
  check_gl(gl_, "creating the glyph atlas");
}

Painter::~Painter() {
  context_.make_current();
  release_target();
  gl_.DeleteTextures(1, &atlas_);
}

void Painter::reset_atlas() {
  const std::vector<std::uint8_t> solid(kSolid * kSolid, 255);
  gl_.BindTexture(GL_TEXTURE_2D, atlas_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kSolid, kSolid, GL_ALPHA, GL_UNSIGNED_BYTE, solid.data());
  slots_.clear();
  shelf_x_ = kSolid + 1;
  shelf_y_ = 0;
  shelf_h_ = kSolid;
}

const Painter::Slot& Painter::place_glyph(char32_t c, int pixels, const Glyph& g) {
  const auto key = std::make_pair(c, pixels);
  if (auto it = slots_.find(key); it != slots_.end()) return it->second;
  if (shelf_x_ + g.width > kAtlasSize) {  // a new shelf below
    shelf_y_ += shelf_h_ + 1;
    shelf_x_ = 0;
    shelf_h_ = 0;
  }
  if (shelf_y_ + g.rows > kAtlasSize) {
    // Full: draw what uses the old glyphs, then start over.
    flush();
    reset_atlas();
    shelf_y_ += shelf_h_ + 1;
    shelf_x_ = 0;
    shelf_h_ = 0;
  }
  const Slot slot{shelf_x_, shelf_y_};
  gl_.BindTexture(GL_TEXTURE_2D, atlas_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexSubImage2D(GL_TEXTURE_2D, 0, slot.x, slot.y, g.width, g.rows, GL_ALPHA, GL_UNSIGNED_BYTE,
                  g.coverage.data());
  shelf_x_ += g.width + 1;  // a texel apart: no bleeding between glyphs
  shelf_h_ = std::max(shelf_h_, g.rows);
  return slots_.emplace(key, slot).first->second;
}

void Painter::release_target() {
  if (fbo_) gl_.DeleteFramebuffers(1, &fbo_);
  if (colour_) gl_.DeleteRenderbuffers(1, &colour_);
  if (stencil_) gl_.DeleteRenderbuffers(1, &stencil_);
  fbo_ = colour_ = stencil_ = 0;
  width_ = height_ = 0;
}

void Painter::prepare_target(int width, int height) {
  if (width == width_ && height == height_) return;
  release_target();
  gl_.GenFramebuffers(1, &fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.GenRenderbuffers(1, &colour_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, colour_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  // Depth is unused, but packed depth-stencil is the format every driver
  // takes, and clearing both together is the fast path (measured).
  gl_.GenRenderbuffers(1, &stencil_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, stencil_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, stencil_);
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char text[96];
    std::snprintf(text, sizeof text, "framebuffer %dx%d incomplete: 0x%04x", width, height, status);
    throw std::runtime_error(text);
  }
  check_gl(gl_, "creating the framebuffer");
  width_ = width;
  height_ = height;
}

void Painter::tessellate(const Shape& shape, double ppu, std::vector<Vertex>& out) {
  // Interior and fringe triangles are gathered apart, then appended in
  // that order (see Mesher).
  std::vector<Vertex>& interior = interior_;
  std::vector<Vertex>& fringes = fringes_;
  interior.clear();
  fringes.clear();
  const double fringe = style_.antialias / ppu;
  if (const auto* p = std::get_if<Polygon>(&shape.geometry)) {
    Mesher(p->fill, fringe, interior, fringes).polygon(p->points);
  } else if (const auto* c = std::get_if<Circle>(&shape.geometry)) {
    Mesher(c->fill, fringe, interior, fringes).disc(c->centre, c->radius, ppu);
  } else if (const auto* l = std::get_if<Polyline>(&shape.geometry)) {
    Mesher m(l->colour, fringe, interior, fringes);
    const std::size_t n = l->points.size();
    const double hw = l->width / 2;
    for (std::size_t i = 0; i + 1 < n; ++i) m.segment(l->points[i], l->points[i + 1], hw);
    if (l->closed && n > 2) m.segment(l->points[n - 1], l->points[0], hw);
    // Round joins wherever the line turns, round caps at open ends.
    for (std::size_t i = 0; i < n; ++i) {
      const bool end = !l->closed && (i == 0 || i + 1 == n);
      if (!end || l->round_caps) m.disc(l->points[i], hw, ppu);
    }
  }
  out.insert(out.end(), interior.begin(), interior.end());
  out.insert(out.end(), fringes.begin(), fringes.end());
}

void Painter::add_text(const Text& text, const View& view, std::vector<Vertex>& out) {
  // Glyphs are laid out on whole pixels, so FreeType's anti-aliased
  // coverage lands on the image as it is (texels map one to one).
  const int pixels = static_cast<int>(std::lround(text.size * view.pixels_per_unit()));
  if (pixels < 1 || pixels > kMaxGlyphPixels) return;
  const std::u32string codes = decode_utf8(text.text);
  if (codes.empty()) return;
  double width = 0;
  int ink_top = 0, ink_bottom = 0;
  bool inked = false;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const Glyph& g = font_.glyph(codes[i], pixels);
    width += g.advance + (i > 0 ? font_.kerning(codes[i - 1], codes[i], pixels) : 0);
    if (g.rows > 0) {
      ink_top = inked ? std::max(ink_top, g.top) : g.top;
      ink_bottom = inked ? std::min(ink_bottom, g.top - g.rows) : g.top - g.rows;
      inked = true;
    }
  }
  const PixelPoint anchor = view.to_pixel(text.anchor);
  double pen = anchor.x;
  if (text.halign == HAlign::centre) pen -= width / 2;
  if (text.halign == HAlign::right) pen -= width;
  double baseline = anchor.y;
  if (text.valign == VAlign::top) baseline += font_.ascender(pixels);
  if (text.valign == VAlign::middle) baseline += (ink_top + ink_bottom) / 2.0;
  baseline = std::round(baseline);

  auto byte = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  const std::uint8_t r = byte(text.colour.r), g8 = byte(text.colour.g), b = byte(text.colour.b),
                     a = byte(text.colour.a);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (i > 0) pen += font_.kerning(codes[i - 1], codes[i], pixels);
    const Glyph& g = font_.glyph(codes[i], pixels);
    if (g.width > 0 && g.rows > 0) {
      const Slot& s = place_glyph(codes[i], pixels, g);
      const double x0 = std::round(pen) + g.left, y0 = baseline - g.top;
      const Vec2 p0 = view.to_world({x0, y0});
      const Vec2 p1 = view.to_world({x0 + g.width, y0 + g.rows});
      const float u0 = static_cast<float>(s.x) / kAtlasSize;
      const float v0 = static_cast<float>(s.y) / kAtlasSize;
      const float u1 = static_cast<float>(s.x + g.width) / kAtlasSize;
      const float v1 = static_cast<float>(s.y + g.rows) / kAtlasSize;
      const float x_0 = static_cast<float>(p0.x), y_0 = static_cast<float>(p0.y);
      const float x_1 = static_cast<float>(p1.x), y_1 = static_cast<float>(p1.y);
      const Vertex q[4] = {{x_0, y_0, u0, v0, r, g8, b, a},
                           {x_1, y_0, u1, v0, r, g8, b, a},
                           {x_1, y_1, u1, v1, r, g8, b, a},
                           {x_0, y_1, u0, v1, r, g8, b, a}};
      for (int k : {0, 1, 2, 0, 2, 3}) out.push_back(q[k]);
    }
    pen += g.advance;
  }
}

void Painter::draw(const std::vector<Vertex>& v) {
  if (v.empty()) return;
  gl_.VertexPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].x);
  gl_.TexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].u);
  gl_.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v[0].r);
  gl_.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
}

void Painter::flush() {
  draw(batch_);
  batch_.clear();
}

Image Painter::paint(const DrawList& list, const View& view) {
  context_.make_current();
  prepare_target(view.width(), view.height());
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.Viewport(0, 0, width_, height_);
  gl_.MatrixMode(GL_PROJECTION);
  gl_.LoadIdentity();
  const ViewBox& box = view.box();
  gl_.Ortho(box.xmin, box.xmax, box.ymin, box.ymax, -1, 1);
  gl_.MatrixMode(GL_MODELVIEW);
  gl_.LoadIdentity();
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.Enable(GL_TEXTURE_2D);
  gl_.BindTexture(GL_TEXTURE_2D, atlas_);
  // Alpha textures: the colour is the vertex's, the alpha the product.
  gl_.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl_.EnableClientState(GL_VERTEX_ARRAY);
  gl_.EnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl_.EnableClientState(GL_COLOR_ARRAY);
  const Rgba& bg = list.background;
  gl_.ClearColor(bg.r, bg.g, bg.b, 1);
  gl_.ClearStencil(0);
  gl_.ClearDepth(1);
  gl_.StencilMask(0xFF);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  stencil_ref_ = 0;

  const double ppu = view.pixels_per_unit();
  batch_.clear();
  for (const Shape& shape : list.shapes) {
    if (const auto* t = std::get_if<Text>(&shape.geometry)) {
      add_text(*t, view, batch_);
    } else if (opaque(shape)) {
      tessellate(shape, ppu, batch_);
    } else {
      // On its own, each pixel once: the stencil test passes where this
      // shape has not drawn yet (a value no other shape of the frame used).
      flush();
      single_.clear();
      tessellate(shape, ppu, single_);
      if (++stencil_ref_ > 255) {
        gl_.Clear(GL_STENCIL_BUFFER_BIT);
        stencil_ref_ = 1;
      }
      gl_.Enable(GL_STENCIL_TEST);
      gl_.StencilFunc(GL_NOTEQUAL, stencil_ref_, 0xFF);
      gl_.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      draw(single_);
      gl_.Disable(GL_STENCIL_TEST);
    }
  }
  flush();
  gl_.DisableClientState(GL_COLOR_ARRAY);
  gl_.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl_.DisableClientState(GL_VERTEX_ARRAY);
  gl_.Disable(GL_TEXTURE_2D);
  gl_.Disable(GL_BLEND);
  check_gl(gl_, "drawing");

  Image image;
  image.width = width_;
  image.height = height_;
  image.bottom_up = true;  // GL's row order; the PNG writer flips
  image.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.Finish();
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl(gl_, "reading the pixels");
  return image;
}

}  // namespace tooluse::render
