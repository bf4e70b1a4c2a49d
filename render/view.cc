#include "render/view.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace tooluse::render {

void validate_view_box(const ViewBox& b, const std::string& what) {
  if (!std::isfinite(b.xmin) || !std::isfinite(b.xmax) || !std::isfinite(b.ymin) ||
      !std::isfinite(b.ymax)) {
    throw core::InputError(what + ": the view must be four finite numbers");
  }
  if (!(b.xmin < b.xmax) || !(b.ymin < b.ymax)) {
    std::ostringstream msg;
    msg << what << ": inverted or empty view (" << b.xmin << "," << b.xmax << "," << b.ymin << ","
        << b.ymax << "): need xmin < xmax and ymin < ymax";
    throw core::InputError(msg.str());
  }
  // GL draws in single precision: a view far smaller or larger than the
  // scene (about 3 units across) or far from it would lose the picture.
  constexpr double kMinSide = 1e-3, kMaxSide = 1e6;
  const double w = b.xmax - b.xmin, h = b.ymax - b.ymin;
  if (w < kMinSide || h < kMinSide || w > kMaxSide || h > kMaxSide ||
      std::max({std::abs(b.xmin), std::abs(b.xmax), std::abs(b.ymin), std::abs(b.ymax)}) >
          kMaxSide) {
    std::ostringstream msg;
    msg << what << ": view (" << b.xmin << "," << b.xmax << "," << b.ymin << "," << b.ymax
        << ") is " << w << " x " << h << ": each side must be in 0.001..1e+06 scene units, "
        << "within 1e+06 of the origin";
    throw core::InputError(msg.str());
  }
}

View::View(const ViewBox& requested, int width, int height) : width_(width), height_(height) {
  validate_view_box(requested, "view");
  if (width < kMinImageSide || width > kMaxImageSide || height < kMinImageSide ||
      height > kMaxImageSide) {
    throw core::InputError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                           ": each side must be in " + std::to_string(kMinImageSide) + ".." +
                           std::to_string(kMaxImageSide));
  }
  // Uniform scale: the smaller of the two fits, the other axis grows.
  scale_ = std::min(width / requested.width(), height / requested.height());
  const double half_w = width / scale_ / 2;
  const double half_h = height / scale_ / 2;
  const double cx = (requested.xmin + requested.xmax) / 2;
  const double cy = (requested.ymin + requested.ymax) / 2;
  box_ = {cx - half_w, cx + half_w, cy - half_h, cy + half_h};
  // Where no growth was needed keep the requested numbers bit for bit, so
  // the corners map exactly.
  if (width / requested.width() <= height / requested.height()) {
    box_.xmin = requested.xmin;
    box_.xmax = requested.xmax;
  }
  if (height / requested.height() <= width / requested.width()) {
    box_.ymin = requested.ymin;
    box_.ymax = requested.ymax;
  }
}

PixelPoint View::to_pixel(Vec2 w) const {
  return {(w.x - box_.xmin) / box_.width() * width_, (box_.ymax - w.y) / box_.height() * height_};
}

Vec2 View::to_world(PixelPoint p) const {
  return {box_.xmin + p.x / width_ * box_.width(), box_.ymax - p.y / height_ * box_.height()};
}

}  // namespace tooluse::render
