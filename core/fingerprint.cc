#include "core/fingerprint.h"

#include <cstdio>

namespace tooluse::core {

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

std::string fingerprint(std::string_view text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(fnv1a(text.data(), text.size())));
  return std::string("fnv1a64:") + hex;
}

}  // namespace tooluse::core
