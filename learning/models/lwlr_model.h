#pragma once
// The locally weighted linear regression (LWLR) sensorimotor model of
// explauto's NonParametric(fwd='LWLR', inv='L-BFGS-B'), as the authors'
// IROS 2016 study configured it ('LWLR-BFGS-EXPLO': k = 10, sigma = 0.1,
// maxfun = 200, ftol = gtol = 0; docs/model.md §4.8). A growing list of
// (x, y) pairs in insertion order, like NearestNeighbourModel.
//
// forward(x), explauto's LWLRForwardModel.predict_y:
// - the K = min(k, size) stored pairs nearest x (Euclidean, in the raw input
//   values: explauto scales neither the distances nor sigma by the bounds;
//   ties to the oldest);
// - weights w_i = exp(-d_i^2 / (2 sigma^2)) over their sum; a weight at or
//   below sum * 1e-10 / dim(x) becomes 0; all equal to 1/K when every
//   exponential underflows to 0;
// - beta = pinv((WX)^T WX) (WX)^T (WY), X's rows (1, x_i), W = diag(w):
//   the squared weights weigh the residuals; numpy's pinv drops the singular
//   values below 1e-15 of the largest (learning/models/truncated_least_squares.h);
// - y = (1, x) beta.
// inverse(goal), explauto's ScipyInverseModel.infer_x: from the x of the
// stored y nearest the goal (its _guess_x_simple, the first of the 10
// nearest), L-BFGS-B over the input bounds on the squared error
// |forward(x) - goal|^2 (learning/models/lbfgsb_minimizer.h), then explauto's
// _enforce_bounds; then NonParametric's exploration noise.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "learning/models/lbfgsb_minimizer.h"
#include "learning/models/nearest_index.h"
#include "learning/models/random.h"
#include "learning/models/space.h"
#include "learning/models/truncated_least_squares.h"

namespace tooluse::learning {

class LwlrModel {
 public:
  static constexpr int kDefaultK = 10;          // 'LWLR-BFGS-EXPLO' (the study's 'NOEXPLO': 20)
  static constexpr double kDefaultSigma = 0.1;  // both of the study's LWLR models

  // `explore`: add noise on inverse (the module whose input is M); `clip_noise`:
  // whether the noisy input is clipped to the input bounds (explauto always
  // clips; the project's MotorClip rule may store it unclipped instead).
  // Requires k >= 1 and sigma > 0 (the caller checks, with the file and line).
  LwlrModel(SpaceDef input, SpaceDef output, bool explore, int k = kDefaultK,
            double sigma = kDefaultSigma, bool clip_noise = true, LbfgsbOptions optimiser = {});

  // Stores a pair; returns its id (the number of pairs stored before it).
  std::uint32_t update(std::span<const double> x, std::span<const double> y);
  std::size_t size() const { return xs_index_.size(); }

  // The LWLR prediction at x, into y (output().size values). Requires size() > 0.
  void forward(std::span<const double> x, std::vector<double>& y) const;
  std::vector<double> forward(std::span<const double> x) const {
    std::vector<double> y;
    forward(x, y);
    return y;
  }
  // |forward(x) - goal|^2, summed in dimension order (explauto's _error).
  double error(std::span<const double> x, std::span<const double> goal) const;

  // Whether inverse() optimises: explauto's NonParametric draws a random
  // input instead while it holds fewer than k pairs (its
  // ExplautoBootstrapError, which the authors' module answers with a
  // uniform input) or while no outcome has differed from the one stored
  // just before it (its bootstrapped_s).
  bool answers() const { return size() >= static_cast<std::size_t>(k_) && outcome_changed_; }

  // explauto's infer_x without the noise: the optimised input into x, from
  // the input of the stored output nearest the goal. Requires size() > 0.
  // Returns the optimiser's account (evaluations, iterations, last task).
  LbfgsbResult optimise(std::span<const double> goal, std::vector<double>& x) const;
  // The same from the input already in x, on the output's dimensions at
  // `positions` only (goal[i] is the target of dimension positions[i]; all
  // dimensions, in order, when empty): a goal in a part of the output (the
  // exploit answer to a test goal, docs/competence.md). Requires size() > 0.
  LbfgsbResult optimise_from(std::span<const double> goal, std::span<const int> positions,
                             std::vector<double>& x) const;
  // The pair optimise() starts from: of the stored outputs nearest the
  // goal, the oldest (explauto takes its k-d tree's first). Requires size() > 0.
  std::uint32_t nearest_output_pair(std::span<const double> goal) const {
    return ys_index_.nearest(goal).id;
  }
  // The module's inverse: uniform in the input bounds (one draw per dim)
  // unless answers(); else optimise() plus, in explore mode, noise sigma_j =
  // noise_fraction() (max_j - min_j), drawn only for the dims of nonzero
  // width as explauto does, clipped unless !clip_noise.
  void inverse(std::span<const double> goal, Random& random, std::vector<double>& x) const;

  // Distance from `point` to the nearest stored y; nullopt when empty.
  std::optional<double> nearest_output_distance(std::span<const double> point) const;

  const SpaceDef& input() const { return input_; }
  const SpaceDef& output() const { return output_; }
  bool explores() const { return explore_; }
  int k() const { return k_; }
  double sigma() const { return sigma_; }
  std::vector<double> x(std::size_t i) const;
  std::vector<double> y(std::size_t i) const;

  // As NearestNeighbourModel's: the study's 0.01 unless a condition sets its own.
  static constexpr double kNoiseFraction = 0.01;
  double noise_fraction() const { return noise_fraction_; }
  void set_noise_fraction(double fraction) { noise_fraction_ = fraction; }

 private:
  SpaceDef input_;
  SpaceDef output_;
  bool explore_;
  int k_;
  double sigma_;
  bool clip_noise_;
  double noise_fraction_ = kNoiseFraction;
  bool outcome_changed_ = false;
  // The inputs, every insertion indexed (k-NN sees copies: each is a row of
  // the regression); the outputs deduplicated (the inverse's start). Both
  // are the store: the model keeps no other copy.
  NearestIndex xs_index_;
  NearestIndex ys_index_;
  // The k nearest inputs of x into neighbours_, ordered by (distance, id),
  // as xs_index_.knn(x, k) gives them, bit for bit.
  void neighbours_of(std::span<const double> x) const;
  // The last search's query, its k nearest and the gap between the k-th
  // and the (k+1)-th distances: a query within a third of that gap of it
  // has the same k nearest (triangle inequality), whose distances to it are
  // computed again, as the search computes them, and sorted. The optimiser's
  // finite-difference gradient asks 12 such queries (1e-8 away) for every
  // point it moves to: they then cost 10 distances, not a search.
  mutable std::vector<double> anchor_;
  mutable std::vector<Neighbour> anchor_neighbours_;
  mutable double anchor_gap_ = -1;     // < 0: no anchor
  mutable std::size_t anchor_size_ = 0;  // the pairs held when it was searched
  // forward()'s and optimise()'s room; logically const.
  mutable std::vector<Neighbour> neighbours_;
  mutable std::vector<double> weights_, design_, targets_, query_, predicted_, row_;
  mutable TruncatedLeastSquares solver_;
  mutable LbfgsbMinimizer minimizer_;
};

}  // namespace tooluse::learning
