#pragma once
// The mapping between the scene (world units, +y up) and an image (pixels,
// origin at the top-left corner, +y down). The scale is the same along both
// axes, so discs stay round: when the image's aspect differs from the
// requested rectangle's, the rectangle grows about its centre to match it.
// Pixel (i, j) covers [i, i+1) x [j, j+1); the top-left corner of the
// (effective) world rectangle is pixel coordinate (0, 0) and its
// bottom-right corner is (width, height), exactly.
#include <string>

#include "sim/vec2.h"

namespace tooluse::render {

using sim::Vec2;

// A world rectangle; valid when finite with xmin < xmax and ymin < ymax.
struct ViewBox {
  double xmin = 0;
  double xmax = 0;
  double ymin = 0;
  double ymax = 0;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

// The sizes accepted for an image, per side.
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 4096;

struct PixelPoint {
  double x = 0;  // columns, from the left edge
  double y = 0;  // rows, from the top edge
};

class View {
 public:
  // Throws core::InputError on an invalid (inverted, empty, non-finite)
  // rectangle or a side outside kMinImageSide..kMaxImageSide.
  View(const ViewBox& requested, int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  const ViewBox& box() const { return box_; }  // the effective rectangle
  double pixels_per_unit() const { return scale_; }

  PixelPoint to_pixel(Vec2 world) const;
  Vec2 to_world(PixelPoint pixel) const;

 private:
  ViewBox box_;
  int width_;
  int height_;
  double scale_;
};

// Throws core::InputError naming `what` unless the box is finite and not inverted.
void validate_view_box(const ViewBox& box, const std::string& what);

}  // namespace tooluse::render
