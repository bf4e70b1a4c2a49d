#include "sim/dmp.h"

#include <algorithm>
#include <cmath>

namespace tooluse::sim {

Dmp::Dmp(const DmpDef& def) : def_(def) {
  const int n = def.basis_per_dof;
  // des_i = linspace(exp(-1), 1.05 - exp(-1), n); c_i = -ln(des_i); h_i = n^1.5 / c_i.
  // The centres are compared with the phase x itself (not with time): this is
  // what produced the authors' movements (SPEC §2.1, a deliberate departure).
  const double lo = std::exp(-1.0);
  const double hi = 1.05 - std::exp(-1.0);
  for (int i = 0; i < n; ++i) {
    double des = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
    double c = -std::log(des);
    centres_.push_back(c);
    widths_.push_back(std::pow(n, 1.5) / c);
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
      v[d] = v[d] + a / def_.tau * def_.dt;
      y[d] = y[d] + v[d] / def_.tau * def_.dt;
      out[k][d] = y[d];
    }
  }
}

}  // namespace tooluse::sim
