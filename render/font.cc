#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <map>
#include <utility>

#include "core/error.h"

namespace tooluse::render {

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size = 0;  // the pixel size last set on the face
  std::map<std::pair<char32_t, int>, Glyph> cache;

  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  void set_size(int pixels) {
    if (pixels == size) return;
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixels)) != 0) {
      throw core::InputError("font: cannot use a size of " + std::to_string(pixels) + " pixels");
    }
    size = pixels;
  }
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()), path_(path) {
  if (FT_Init_FreeType(&impl_->library) != 0) {
    throw core::InputError("cannot initialise FreeType");
  }
  if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face) != 0) {
    throw core::InputError("cannot open the font '" + path + "'");
  }
}

Font::~Font() = default;

const Glyph& Font::glyph(char32_t c, int pixels) {
  const auto key = std::make_pair(c, pixels);
  if (auto it = impl_->cache.find(key); it != impl_->cache.end()) return it->second;
  impl_->set_size(pixels);
  FT_Face face = impl_->face;
  const FT_UInt index = FT_Get_Char_Index(face, c);
  if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT) != 0 ||
      FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) != 0) {
    throw core::InputError("font '" + path_ + "': cannot render code point " + std::to_string(c));
  }
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  Glyph g;
  g.width = static_cast<int>(bitmap.width);
  g.rows = static_cast<int>(bitmap.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = static_cast<double>(slot->advance.x) / 64.0;
  g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
  for (int y = 0; y < g.rows; ++y) {
    // The pitch may be padded (or negative for bottom-up bitmaps).
    const unsigned char* src = bitmap.buffer + static_cast<std::ptrdiff_t>(y) * bitmap.pitch;
    std::copy(src, src + g.width, g.coverage.begin() + static_cast<std::ptrdiff_t>(y) * g.width);
  }
  return impl_->cache.emplace(key, std::move(g)).first->second;
}

double Font::kerning(char32_t left, char32_t right, int pixels) {
  FT_Face face = impl_->face;
  if (!FT_HAS_KERNING(face)) return 0;
  impl_->set_size(pixels);
  FT_Vector delta{};
  FT_Get_Kerning(face, FT_Get_Char_Index(face, left), FT_Get_Char_Index(face, right),
                 FT_KERNING_DEFAULT, &delta);
  return static_cast<double>(delta.x) / 64.0;
}

double Font::ascender(int pixels) {
  impl_->set_size(pixels);
  return static_cast<double>(impl_->face->size->metrics.ascender) / 64.0;
}

std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto b = static_cast<unsigned char>(text[i]);
    std::size_t extra = 0;
    char32_t c = 0;
    if (b < 0x80) {
      c = b;
    } else if ((b & 0xE0) == 0xC0) {
      extra = 1;
      c = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      extra = 2;
      c = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      extra = 3;
      c = b & 0x07;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    bool valid = i + extra < text.size();
    for (std::size_t k = 1; valid && k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xC0) == 0x80;
      c = (c << 6) | (next & 0x3F);
    }
    if (!valid) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(c);
    i += extra + 1;
  }
  return out;
}

}  // namespace tooluse::render
