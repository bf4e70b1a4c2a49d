#pragma once
// The values of `tooluse render --size` and `--view`, parsed and checked
// (a core::InputError names the option and the value).
#include <string>
#include <utility>

#include "render/view.h"

namespace tooluse::apps {

// "WxH", each side in render::kMinImageSide..kMaxImageSide.
std::pair<int, int> parse_size(const std::string& text);
// "xmin,xmax,ymin,ymax", a valid view box.
render::ViewBox parse_view(const std::string& text);

}  // namespace tooluse::apps
