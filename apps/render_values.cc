#include "apps/render_values.h"

#include <charconv>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace tooluse::apps {

namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

std::pair<int, int> parse_size(const std::string& text) {
  const std::string bad = "--size '" + text + "': expected WxH with W and H in " +
                          std::to_string(render::kMinImageSide) + ".." +
                          std::to_string(render::kMaxImageSide) + " (e.g. 800x800)";
  const auto x = text.find('x');
  if (x == std::string::npos) throw core::InputError(bad);
  auto number = [&](std::string_view s) {
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) throw core::InputError(bad);
    if (v < render::kMinImageSide || v > render::kMaxImageSide) throw core::InputError(bad);
    return static_cast<int>(v);
  };
  const std::string_view all(text);
  return {number(all.substr(0, x)), number(all.substr(x + 1))};
}

render::ViewBox parse_view(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    item = trim(item);
    double d = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), d);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size()) {
      throw core::InputError("--view '" + text + "': '" + item + "' is not a number");
    }
    v.push_back(d);
  }
  if (v.size() != 4) {
    throw core::InputError("--view '" + text + "': expected 4 numbers xmin,xmax,ymin,ymax");
  }
  render::ViewBox box{v[0], v[1], v[2], v[3]};
  render::validate_view_box(box, "--view '" + text + "'");
  return box;
}

}  // namespace tooluse::apps
