#pragma once
// Bound-constrained minimisation by L-BFGS-B, driven as scipy 0.15.1's
// `minimize(method='L-BFGS-B')` drives it without a gradient: the version
// the authors' IROS 2016 runs used (their README: numpy 1.10.1, scipy
// 0.15.1), through explauto's BFGSInverseModel (learning/models/lwlr_model.h).
//
// The optimiser is Nocedal and Morales' L-BFGS-B 3.0 itself, Debian's
// liblbfgsb (the Fortran code scipy ships, with scipy's patches; Debian's
// python3-scipy links this very library), so the iterates are scipy's for
// the same function values. Chosen over nlopt's LD_LBFGS and dlib's
// find_min_box_constrained, which are other algorithms: different
// iterates, a different budget, and so different inverses.
//
// What scipy 0.15.1 adds around the Fortran, kept here:
// - the gradient by forward differences, g_k = (f(x + 1e-8 e_k) - f(x)) / 1e-8,
//   the step absolute and taken whatever the bounds (x + h may leave them);
// - maxfun counts every evaluation, the differences' included (1 + n per
//   gradient), and is checked before each evaluation the optimiser asks
//   for: past it the run stops at the point asked for, not evaluated
//   (scipy 0.17 and later check only between iterations and return an
//   iterate: other inverses);
// - factr = ftol / DBL_EPSILON, pgtol = gtol; maxcor corrections; at most
//   20 line-search steps per iteration (L-BFGS-B 3.0's own limit, scipy's
//   later maxls default).
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "sim/vec2.h"

namespace tooluse::learning {

struct LbfgsbOptions {
  int maxfun = 200;       // explauto's BFGSInverseModel default, and the authors' setting
  double ftol = 0;        // the authors' setting (explauto's default 1e-5)
  double gtol = 0;        // the authors' setting (explauto's default 1e-3)
  int maxcor = 10;        // explauto's default
  double epsilon = 1e-8;  // scipy's finite-difference step
};

struct LbfgsbResult {
  int evaluations = 0;  // of f, the differences' included
  int iterations = 0;
  std::string task;  // L-BFGS-B's last message ("STOP: TOTAL NO. of f AND g ...")
};

class LbfgsbMinimizer {
 public:
  using Function = std::function<double(std::span<const double>)>;

  explicit LbfgsbMinimizer(LbfgsbOptions options = {}) : options_(options) {}
  const LbfgsbOptions& options() const { return options_; }

  // Minimises f over the box from x (the start, in place; L-BFGS-B projects
  // it into the box first), leaving in x the point the run ended at.
  LbfgsbResult minimize(const Function& f, std::span<const sim::Interval> bounds,
                        std::vector<double>& x);

 private:
  LbfgsbOptions options_;
  // The Fortran's work arrays, kept between runs (no allocation per inverse).
  std::vector<double> lower_, upper_, gradient_, wa_, dsave_, probe_;
  std::vector<int> nbd_, iwa_, lsave_, isave_;
};

}  // namespace tooluse::learning
