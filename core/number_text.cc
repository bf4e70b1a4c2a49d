#include "core/number_text.h"

#include <charconv>

namespace tooluse::core {

std::string format_number(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace tooluse::core
