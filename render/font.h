#pragma once
// Glyphs from a TrueType file through FreeType: anti-aliased 8-bit coverage
// bitmaps at a pixel size, cached, and the pen advances to lay out a line.
// FreeType's types stay in font.cc.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tooluse::render {

struct Glyph {
  int width = 0;                       // bitmap columns
  int rows = 0;                        // bitmap rows
  int left = 0;                        // pen position to the bitmap's left edge, pixels
  int top = 0;                         // baseline to the bitmap's top edge, pixels (up positive)
  double advance = 0;                  // pen advance, pixels
  std::vector<std::uint8_t> coverage;  // rows * width, top row first
};

class Font {
 public:
  // Throws core::InputError if the file cannot be opened as a font.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // The glyph of code point `c` at `pixels` per em (a missing glyph is the
  // font's .notdef box). The reference stays valid as long as the font.
  const Glyph& glyph(char32_t c, int pixels);
  // Extra pen displacement between two glyphs, pixels (0 without kerning).
  double kerning(char32_t left, char32_t right, int pixels);
  // Baseline to the top of the tallest letters, pixels.
  double ascender(int pixels);
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

// UTF-8 to code points; an invalid byte becomes U+FFFD.
std::u32string decode_utf8(std::string_view text);

}  // namespace tooluse::render
