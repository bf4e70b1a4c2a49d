#pragma once
// Reading PNG files back through libpng (tests check rendered pixels; tools
// may compare pictures). Any bit depth and colour type becomes 8-bit RGBA,
// rows stored top to bottom; alpha is 255 where the file has none.
#include <filesystem>

#include "render/image.h"

namespace tooluse::render {

// Throws core::InputError naming the file on a missing or corrupt file.
Image read_png(const std::filesystem::path& path);

}  // namespace tooluse::render
