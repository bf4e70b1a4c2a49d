#pragma once
// The input values of nearest-neighbour models (docs/model.md §4.2), kept once for
// the models that read the same space. In the hierarchy, mod2 and mod5 both
// read the hand and, under the `informative` rule, learn from the same
// trials (both when the hand left its rest), so each trial's hand values
// would otherwise be stored twice: 22 MB of H1's 200 at 300 000 iterations.
// A shared store keeps a value only when it differs, bit for bit, from the
// row it stored last, and each model keeps the row numbers of its pairs.
// Models that share nothing keep their values here too, one row per pair,
// with no row numbers. (Since 2026-12-24 a model whose input one module
// produces reads the values that module stored in the same trial from it,
// NearestNeighbourModel::read_inputs_from(); such a store keeps the rest.)
#include <cstdint>
#include <span>

#include "core/realloc_buffer.h"

namespace tooluse::learning {

class InputRows {
 public:
  // `shared`: several models add to this store (see above).
  InputRows(int dims, bool shared);

  // Stores `x` (dims() values) and returns its row; a shared store returns
  // the last row instead when it holds the same bits.
  std::uint32_t add(std::span<const double> x);
  std::span<const double> row(std::uint32_t r) const {
    return {values_.data() + std::size_t(r) * dims_, std::size_t(dims_)};
  }
  std::size_t rows() const { return values_.size() / std::size_t(dims_); }
  int dims() const { return dims_; }
  bool shared() const { return shared_; }

 private:
  int dims_;
  bool shared_;
  core::ReallocBuffer<double> values_;  // flat; grows without copying (core/realloc_buffer.h)
};

}  // namespace tooluse::learning
