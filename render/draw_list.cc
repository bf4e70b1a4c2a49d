#include "render/draw_list.h"

namespace tooluse::render {

bool operator==(const Rgba& a, const Rgba& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

const Shape* DrawList::find(std::string_view tag) const {
  for (const Shape& s : shapes) {
    if (s.tag == tag) return &s;
  }
  return nullptr;
}

std::vector<const Shape*> DrawList::find_all(std::string_view prefix) const {
  std::vector<const Shape*> out;
  for (const Shape& s : shapes) {
    if (std::string_view(s.tag).substr(0, prefix.size()) == prefix) out.push_back(&s);
  }
  return out;
}

}  // namespace tooluse::render
