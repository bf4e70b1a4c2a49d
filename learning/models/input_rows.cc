#include "learning/models/input_rows.h"

#include <cassert>
#include <cstring>

namespace tooluse::learning {

InputRows::InputRows(int dims, bool shared) : dims_(dims), shared_(shared) { assert(dims > 0); }

std::uint32_t InputRows::add(std::span<const double> x) {
  assert(static_cast<int>(x.size()) == dims_);
  const std::size_t n = rows();
  // Bit for bit: a row must give back exactly what each model added (-0.0
  // is not 0.0 here).
  if (shared_ && n > 0 &&
      std::memcmp(values_.data() + (n - 1) * dims_, x.data(), x.size_bytes()) == 0) {
    return static_cast<std::uint32_t>(n - 1);
  }
  values_.append(x.data(), x.size());
  return static_cast<std::uint32_t>(n);
}

}  // namespace tooluse::learning
