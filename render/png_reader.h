#pragma once
// Reading PNG files back through libpng (tests check rendered pixels; tools
// may compare pictures). Any bit depth and colour type becomes 8-bit RGBA,
// rows stored top to bottom; alpha is 255 where the file has none.
#include <filesystem>
#include <string>

#include "render/image.h"

namespace tooluse::render {

// Throws core::InputError naming the file on a missing or corrupt file.
Image read_png(const std::filesystem::path& path);

// The "Software" text chunk of the PNG file at `path` (PngOptions::software),
// read from the chunks before the image data without decoding anything;
// empty if the file is not a PNG, cannot be read or has no such chunk.
std::string png_software(const std::filesystem::path& path);

}  // namespace tooluse::render
