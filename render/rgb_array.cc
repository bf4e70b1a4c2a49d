#include "render/rgb_array.h"

#include <stdexcept>
#include <string>

namespace tooluse::render {

void copy_rgb_top_down(const Image& image, std::span<std::uint8_t> out) {
  const std::size_t w = static_cast<std::size_t>(image.width);
  const std::size_t h = static_cast<std::size_t>(image.height);
  if (out.size() != w * h * 3) {
    throw std::invalid_argument("copy_rgb_top_down: " + std::to_string(out.size()) +
                                " bytes given for a " + std::to_string(w) + "x" +
                                std::to_string(h) + " RGB image");
  }
  std::uint8_t* dst = out.data();
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = image.row(static_cast<int>(y));
    for (std::size_t x = 0; x < w; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
}

}  // namespace tooluse::render
