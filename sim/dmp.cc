#include "sim/dmp.h"

#include <algorithm>
#include <cmath>

namespace tooluse::sim {

Dmp::Dmp(const DmpDef& def) : def_(def) {
  const int n = def.basis_per_dof;
  // des_i = linspace(exp(-1), 1.05 - exp(-1), n); c_i = -ln(des_i); h_i = n^1.5 / c_i.
  // The centres are compared with the phase x itself (not with time): this is
  // what produced the authors' movements (docs/model.md §2.1, a deliberate departure).
  const double lo = std::exp(-1.0);
  const double hi = 1.05 - std::exp(-1.0);
  for (int i = 0; i < n; ++i) {
    double des = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
    double c = -std::log(des);
    centres_.push_back(c);
    widths_.push_back(std::pow(n, 1.5) / c);
  }
  // a / 2^k and a * 2^-k are the same real number, so they round to the
  // same double (subnormal, infinite and NaN results included), provided
  // 2^-k is itself a normal double; a / 1 is a.
  int exponent = 0;
  if (def.tau == 1.0) {
    tau_scaling_ = TauScaling::identity;
  } else if (def.tau > 0 && std::frexp(def.tau, &exponent) == 0.5) {
    const double inverse = std::ldexp(1.0, 1 - exponent);
    if (std::isnormal(inverse)) {
      tau_scaling_ = TauScaling::multiply;
      inverse_tau_ = inverse;
    }
  }
  // The canonical system is the same for every movement: tabulate psi_i(x_k).
  double x = 1.0;
  for (int k = 0; k < def.steps; ++k) {
    x = x - def.alpha_x * x * def.dt / def.tau;
    phases_.push_back(x);
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      double d = x - centres_[i];
      double psi = std::exp(-widths_[i] * d * d);
      psi_.push_back(psi);
      sum += psi;
    }
    psi_sum_.push_back(sum);
  }
}

CommandTrajectory Dmp::rollout(std::span<const double> motor) const {
  CommandTrajectory out;
  rollout(motor, out);
  return out;
}

void Dmp::rollout_flat(std::span<const double> motor, std::vector<double>& out) const {
  const int n = def_.basis_per_dof;
  const int dofs = def_.dofs;
  out.resize(static_cast<std::size_t>(def_.steps) * dofs);
  std::vector<double> goal(dofs, 0.0), w(static_cast<std::size_t>(dofs) * n), y(dofs, 0.0),
      v(dofs, 0.0);
  for (int d = 0; d < dofs; ++d) {
    for (int b = 0; b < n; ++b) {
      w[d * n + b] = std::clamp(motor[d * n + b], -1.0, 1.0) * def_.weight_scale;
    }
    if (def_.goal_in_motor) goal[d] = std::clamp(motor[n * dofs + d], -1.0, 1.0);
  }
  const double y0 = 0.0;
  for (int k = 0; k < def_.steps; ++k) {
    const double x = phases_[k];
    const double* psi = &psi_[static_cast<std::size_t>(k) * n];
    for (int d = 0; d < dofs; ++d) {
      double weighted = 0;
      for (int b = 0; b < n; ++b) weighted += psi[b] * w[d * n + b];
      double front = goal[d] == y0 ? x : x * (goal[d] - y0);
      double f = front * weighted / psi_sum_[k];
      double a = def_.alpha_y * (def_.beta_y * (goal[d] - y[d]) - v[d]) + f;
      v[d] = v[d] + a / def_.tau * def_.dt;
      y[d] = y[d] + v[d] / def_.tau * def_.dt;
      out[static_cast<std::size_t>(k) * dofs + d] = y[d];
    }
  }
}

void Dmp::rollout(std::span<const double> motor, CommandTrajectory& out) const {
  const int n = def_.basis_per_dof;
  out.resize(def_.steps);
  std::array<double, kDofs> goal{};
  std::array<double, kDofs * 64> w{};
  for (int d = 0; d < kDofs; ++d) {
    for (int b = 0; b < n; ++b) {
      w[d * n + b] = std::clamp(motor[d * n + b], -1.0, 1.0) * def_.weight_scale;
    }
    if (def_.goal_in_motor) goal[d] = std::clamp(motor[n * kDofs + d], -1.0, 1.0);
  }
  const double y0 = 0.0;
  std::array<double, kDofs> y{}, v{};
  const TauScaling scaling = tau_scaling_;
  const double tau = def_.tau, inverse_tau = inverse_tau_;
  auto over_tau = [&](double a) {
    return scaling == TauScaling::identity ? a
           : scaling == TauScaling::multiply ? a * inverse_tau
                                             : a / tau;
  };
  for (int k = 0; k < def_.steps; ++k) {
    const double x = phases_[k];
    const double* psi = &psi_[static_cast<std::size_t>(k) * n];
    for (int d = 0; d < kDofs; ++d) {
      double weighted = 0;
      for (int b = 0; b < n; ++b) weighted += psi[b] * w[d * n + b];
      // Front term: x when the goal equals the start exactly, else x (g - y0).
      double front = goal[d] == y0 ? x : x * (goal[d] - y0);
      double f = front * weighted / psi_sum_[k];
      double a = def_.alpha_y * (def_.beta_y * (goal[d] - y[d]) - v[d]) + f;
      v[d] = v[d] + over_tau(a) * def_.dt;
      y[d] = y[d] + over_tau(v[d]) * def_.dt;
      out[k][d] = y[d];
    }
  }
}

}  // namespace tooluse::sim
