#pragma once
// An 8-bit picture as the painter reads it back: RGBA, because GL hands
// RGBA over with a plain copy while RGB costs a conversion (1.7 ms against
// 0.1 ms at 800x800, measured); the PNG writer drops the alpha byte, our
// pictures being opaque. Rows stay bottom-up as GL gives them (copying
// 2.5 MB to flip them would cost more than the drawing): the PNG writer
// flips them once, for free, by the order of its row pointers.
#include <array>
#include <cstdint>
#include <vector>

namespace tooluse::render {

struct Image {
  int width = 0;
  int height = 0;
  bool bottom_up = false;          // true: the first stored row is the bottom one (GL's order)
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, rows packed

  // Row `y` counted from the top, whatever the storage order.
  const std::uint8_t* row(int y) const {
    const int stored = bottom_up ? height - 1 - y : y;
    return rgba.data() + static_cast<std::size_t>(stored) * width * 4;
  }
  // The colour (without alpha) in column x, row y from the top.
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::uint8_t* p = row(y) + static_cast<std::size_t>(x) * 4;
    return {p[0], p[1], p[2]};
  }
};

}  // namespace tooluse::render
