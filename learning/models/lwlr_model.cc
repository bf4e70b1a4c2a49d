#include "learning/models/lwlr_model.h"

#include <cassert>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tooluse::learning {

LwlrModel::LwlrModel(SpaceDef input, SpaceDef output, bool explore, int k, double sigma,
                     bool clip_noise, LbfgsbOptions optimiser)
    : input_(std::move(input)),
      output_(std::move(output)),
      explore_(explore),
      k_(k),
      sigma_(sigma),
      clip_noise_(clip_noise),
      xs_index_(input_.size, /*deduplicate=*/false),
      ys_index_(output_.size, /*deduplicate=*/true),
      minimizer_(optimiser) {
  assert(k_ >= 1 && sigma_ > 0);
}

std::uint32_t LwlrModel::update(std::span<const double> x, std::span<const double> y) {
  assert(static_cast<int>(x.size()) == input_.size && static_cast<int>(y.size()) == output_.size);
  if (size() > 0 && !outcome_changed_) {
    // explauto compares the new outcome with the one stored just before it
    // (NonParametric.update); values compare as numbers (0.0 == -0.0).
    const std::uint32_t last = static_cast<std::uint32_t>(size() - 1);
    row_.resize(static_cast<std::size_t>(output_.size));
    ys_index_.distinct_point(ys_index_.distinct_of(last), row_.data());
    for (int j = 0; j < output_.size; ++j) outcome_changed_ |= !(row_[j] == y[j]);
  }
  ys_index_.add(y);
  return xs_index_.add(x);
}

std::vector<double> LwlrModel::x(std::size_t i) const {
  std::vector<double> out(static_cast<std::size_t>(input_.size));
  xs_index_.distinct_point(static_cast<std::uint32_t>(i), out.data());
  return out;
}

std::vector<double> LwlrModel::y(std::size_t i) const {
  return ys_index_.point(static_cast<std::uint32_t>(i));
}

void LwlrModel::neighbours_of(std::span<const double> x) const {
  const int dx = input_.size;
  if (anchor_gap_ >= 0 && anchor_size_ == size()) {
    double moved2 = 0;
    for (int d = 0; d < dx; ++d) moved2 += (x[d] - anchor_[d]) * (x[d] - anchor_[d]);
    // Strictly within a third of the gap, with room for the rounding of
    // the computed distances: then every one of the k is nearer x than any
    // other point, and the k are the search's answer.
    if (3 * std::sqrt(moved2) < anchor_gap_) {
      neighbours_ = anchor_neighbours_;
      row_.resize(static_cast<std::size_t>(dx));
      for (Neighbour& n : neighbours_) {
        // The search's sum: dims in order from 0, no contraction (row_distances.h).
        xs_index_.distinct_point(n.id, row_.data());
        double sum = 0;
        for (int d = 0; d < dx; ++d) {
          const double e = x[d] - row_[d];
          sum += e * e;
        }
        n.squared_distance = sum;
      }
      std::sort(neighbours_.begin(), neighbours_.end(), nearer);  // knn()'s order
      return;
    }
  }
  xs_index_.knn(x, k_ + 1, neighbours_);
  const std::size_t k = static_cast<std::size_t>(k_);
  double gap = std::numeric_limits<double>::infinity();  // every pair is a neighbour
  if (neighbours_.size() > k) {
    const double inner = std::sqrt(neighbours_[k - 1].squared_distance);
    const double outer = std::sqrt(neighbours_[k].squared_distance);
    gap = (outer - inner) - 1e-9 * (1 + outer);
    neighbours_.resize(k);
  }
  anchor_.assign(x.begin(), x.end());
  anchor_neighbours_ = neighbours_;
  anchor_gap_ = gap > 0 ? gap : -1;
  anchor_size_ = size();
}

void LwlrModel::forward(std::span<const double> xq, std::vector<double>& y) const {
  assert(size() > 0 && static_cast<int>(xq.size()) == input_.size);
  const int dx = input_.size, dy = output_.size, cols = dx + 1;
  neighbours_of(xq);
  const int rows = static_cast<int>(neighbours_.size());
  // The weights as explauto's LWLRForwardModel._weights computes them, from
  // the distance (its k-d tree returns distances, which it squares again).
  const double sigma_sq = sigma_ * sigma_;
  std::vector<double>& w = weights_;
  w.resize(static_cast<std::size_t>(rows));
  double wsum = 0;
  for (int i = 0; i < rows; ++i) {
    const double d = std::sqrt(neighbours_[i].squared_distance);
    w[i] = std::exp(-(d * d) / (2 * sigma_sq));
    wsum += w[i];
  }
  if (wsum == 0) {
    for (int i = 0; i < rows; ++i) w[i] = 1.0 / rows;
  } else {
    const double eps = wsum * 1e-10 / dx;
    for (int i = 0; i < rows; ++i) w[i] = w[i] > eps ? w[i] / wsum : 0.0;
  }
  // WX (rows (w_i, w_i x_i)) and WY.
  design_.resize(static_cast<std::size_t>(rows) * cols);
  targets_.resize(static_cast<std::size_t>(rows) * dy);
  for (int i = 0; i < rows; ++i) {
    double* r = design_.data() + static_cast<std::size_t>(i) * cols;
    const std::uint32_t id = neighbours_[i].id;
    xs_index_.distinct_point(id, r + 1);
    r[0] = w[i];
    for (int j = 1; j < cols; ++j) r[j] *= w[i];
    double* t = targets_.data() + static_cast<std::size_t>(i) * dy;
    ys_index_.distinct_point(ys_index_.distinct_of(id), t);
    for (int j = 0; j < dy; ++j) t[j] *= w[i];
  }
  // y = (1, x) pinv((WX)^T WX) (WX)^T (WY) = (1, x) pinv(WX) (WY), with
  // numpy's cutoff, without forming beta.
  query_.resize(static_cast<std::size_t>(cols));
  query_[0] = 1;
  for (int c = 1; c < cols; ++c) query_[c] = xq[c - 1];
  solver_.predict(rows, cols, design_.data(), dy, targets_.data(), query_.data(), y);
}

double LwlrModel::error(std::span<const double> x, std::span<const double> goal) const {
  forward(x, predicted_);
  double sum = 0;
  for (int j = 0; j < output_.size; ++j) {
    const double e = predicted_[j] - goal[j];
    sum += e * e;
  }
  return sum;
}

LbfgsbResult LwlrModel::optimise(std::span<const double> goal, std::vector<double>& x) const {
  assert(size() > 0 && static_cast<int>(goal.size()) == output_.size);
  x.resize(static_cast<std::size_t>(input_.size));
  xs_index_.distinct_point(nearest_output_pair(goal), x.data());
  return optimise_from(goal, {}, x);
}

LbfgsbResult LwlrModel::optimise_from(std::span<const double> goal, std::span<const int> positions,
                                      std::vector<double>& x) const {
  assert(size() > 0 && static_cast<int>(x.size()) == input_.size);
  auto part_error = [&](std::span<const double> m) {
    forward(m, predicted_);
    double sum = 0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const double e = predicted_[positions[i]] - goal[i];
      sum += e * e;
    }
    return sum;
  };
  const LbfgsbResult result =
      positions.empty()
          ? minimizer_.minimize([&](std::span<const double> m) { return error(m, goal); },
                                input_.bounds, x)
          : minimizer_.minimize(part_error, input_.bounds, x);
  // explauto's _enforce_bounds: a violation within a 1e-10 of the range is
  // rounding, put back on the bound; a larger one is left as it is.
  for (int j = 0; j < input_.size; ++j) {
    const sim::Interval& b = input_.bounds[j];
    const double slack = (b.max - b.min) / 1e10;
    if (x[j] < b.min && x[j] > b.min - slack) x[j] = b.min;
    if (x[j] > b.max && x[j] < b.max + slack) x[j] = b.max;
  }
  return result;
}

void LwlrModel::inverse(std::span<const double> goal, Random& random,
                        std::vector<double>& x) const {
  if (!answers()) {
    random.uniform_in(input_.bounds, x);
    return;
  }
  optimise(goal, x);
  if (!explore_) return;
  for (int j = 0; j < input_.size; ++j) {
    const sim::Interval& b = input_.bounds[j];
    if (!(b.width() > 0)) continue;  // explauto draws only where sigma_expl > 0
    x[j] += noise_fraction_ * b.width() * random.normal();
    if (clip_noise_) x[j] = b.clip(x[j]);
  }
}

std::optional<double> LwlrModel::nearest_output_distance(std::span<const double> point) const {
  if (size() == 0) return std::nullopt;
  return std::sqrt(ys_index_.nearest(point).squared_distance);
}

}  // namespace tooluse::learning
