#pragma once
// An Image as the array NumPy users and gymnasium's `rgb_array` render mode
// expect: height x width x 3 bytes, rows from the top, RGB without alpha.
// The painter hands over bottom-up RGBA (render/image.h says why); this is
// the one copy that turns it around, for callers that keep pixels in
// memory rather than writing a PNG.
#include <cstdint>
#include <span>

#include "render/image.h"

namespace tooluse::render {

// Writes image.height * image.width * 3 bytes into `out` (exactly that
// size, or std::invalid_argument).
void copy_rgb_top_down(const Image& image, std::span<std::uint8_t> out);

}  // namespace tooluse::render
