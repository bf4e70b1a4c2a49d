#pragma once
// Discrete Dynamical Movement Primitives, one per DOF, sharing one canonical
// system (docs/model.md §2.1). The basis activations depend only on the phase, which
// is the same for every movement, so they are computed once per profile.
#include <array>
#include <span>
#include <vector>

#include "sim/profile.h"

namespace tooluse::sim {

// Row t = the commanded positions of step t: three joints (normalised angles) and the gripper.
using CommandRow = std::array<double, kDofs>;
using CommandTrajectory = std::vector<CommandRow>;

class Dmp {
 public:
  explicit Dmp(const DmpDef& def);

  // Motor vector (motor_dims values, clipped to [-1,1] here) -> `steps` rows,
  // not clipped (the arm clips). The caller has checked length and finiteness.
  // The classic arm's four DOFs (def().dofs == kDofs).
  CommandTrajectory rollout(std::span<const double> motor) const;
  void rollout(std::span<const double> motor, CommandTrajectory& out) const;
  // Any number of DOFs: out[k * dofs + d] is DOF d at step k. The same
  // arithmetic as rollout(), in the same order, so the two agree bit for bit.
  void rollout_flat(std::span<const double> motor, std::vector<double>& out) const;

  const DmpDef& def() const { return def_; }
  const std::vector<double>& centres() const { return centres_; }
  const std::vector<double>& widths() const { return widths_; }
  // Phase x after step k (k = 0..steps-1).
  double phase(int k) const { return phases_[k]; }

 private:
  DmpDef def_;
  std::vector<double> centres_;  // c_i
  std::vector<double> widths_;   // h_i
  std::vector<double> phases_;   // x_k, one per step
  std::vector<double> psi_;      // psi_i(x_k), row-major [k][i]
  std::vector<double> psi_sum_;  // sum_i psi_i(x_k)
  // How rollout() computes a / tau. Each step's v and y wait for the
  // previous step's, so the two divisions by tau a step were most of a
  // rollout's latency. When tau is a power of two, a / tau is a * (1 / tau)
  // bit for bit, and when tau is 1 (both profiles) it is a itself.
  enum class TauScaling { identity, multiply, divide };
  TauScaling tau_scaling_ = TauScaling::divide;
  double inverse_tau_ = 0;  // 1 / tau, for multiply
};

}  // namespace tooluse::sim
