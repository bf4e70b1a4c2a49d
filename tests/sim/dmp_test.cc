#include "sim/dmp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "sim/profile.h"

namespace tooluse::sim {
namespace {

// docs/model.md §8: the motor vector of the reference rows.
const std::vector<double> kReference = {0.48981662,  -0.23193498, 0.26313222,  -0.29216035,
                                        0.28578779,  -0.63969026, 0.82305975,  0.86425687,
                                        -0.05611152, -0.34211432, -0.60495534, -0.93206953};

TEST(Dmp, BasisCentresAndWidthsMatchTheSpec) {
  Dmp three(load_profile("paper")->environment.dmp);
  ASSERT_EQ(three.centres().size(), 3u);
  EXPECT_NEAR(three.centres()[0], 1.000000, 1e-6);
  EXPECT_NEAR(three.centres()[1], 0.644357, 1e-6);
  EXPECT_NEAR(three.centres()[2], 0.382549, 1e-6);
  EXPECT_NEAR(three.widths()[0], 5.196152, 1e-6);
  EXPECT_NEAR(three.widths()[1], 8.064089, 1e-6);
  EXPECT_NEAR(three.widths()[2], 13.582977, 1e-6);
  Dmp two(load_profile("cogsci2016")->environment.dmp);
  ASSERT_EQ(two.centres().size(), 2u);
  EXPECT_NEAR(two.centres()[0], 1.000000, 1e-6);
  EXPECT_NEAR(two.centres()[1], 0.382549, 1e-6);
  EXPECT_NEAR(two.widths()[0], 2.828427, 1e-6);
  EXPECT_NEAR(two.widths()[1], 7.393636, 1e-6);
}

TEST(Dmp, PhaseDecaysByAlphaXDtPerStep) {
  Dmp dmp(load_profile("cogsci2016")->environment.dmp);
  EXPECT_NEAR(dmp.phase(0), 0.960000, 1e-6);
  EXPECT_NEAR(dmp.phase(1), 0.921600, 1e-6);
  EXPECT_NEAR(dmp.phase(15), 0.520403, 1e-6);
  EXPECT_NEAR(dmp.phase(32), 0.259986, 1e-6);
  EXPECT_NEAR(dmp.phase(49), 0.129886, 1e-6);
}

TEST(Dmp, Cogsci2016ReferenceRows) {
  Dmp dmp(load_profile("cogsci2016")->environment.dmp);
  CommandTrajectory q = dmp.rollout(kReference);
  ASSERT_EQ(q.size(), 50u);
  struct Row {
    int step;
    CommandRow expected;
  };
  const Row rows[] = {{0, {-0.032690, -0.143190, -0.250201, -0.824507}},
                      {1, {-0.055640, -0.244429, -0.422554, -1.420005}},
                      {15, {-0.067519, -0.322219, -0.377869, -2.391928}},
                      {32, {-0.052021, -0.285941, -0.351593, -1.689843}},
                      {49, {-0.053069, -0.309363, -0.464537, -1.311734}}};
  for (const Row& r : rows) {
    for (int d = 0; d < kDofs; ++d) {
      EXPECT_NEAR(q[r.step][d], r.expected[d], 1e-5) << "step " << r.step << " dof " << d;
    }
  }
}

TEST(Dmp, PaperReferenceRows) {
  Dmp dmp(load_profile("paper")->environment.dmp);
  CommandTrajectory q = dmp.rollout(kReference);
  struct Row {
    int step;
    CommandRow expected;
  };
  const Row rows[] = {{0, {0.081495, -0.035727, 0.254742, -0.131376}},
                      {12, {0.069754, -0.056164, 0.558863, -0.483905}},
                      {25, {0.055800, -0.141292, 0.178662, -0.383831}},
                      {49, {0.031037, -0.080674, 0.033736, -0.159365}}};
  for (const Row& r : rows) {
    for (int d = 0; d < kDofs; ++d) {
      EXPECT_NEAR(q[r.step][d], r.expected[d], 1e-5) << "step " << r.step << " dof " << d;
    }
  }
}

TEST(Dmp, ZeroMotorStaysAtRest) {
  Dmp dmp(load_profile("paper")->environment.dmp);
  for (const CommandRow& row : dmp.rollout(std::vector<double>(12, 0.0))) {
    for (double v : row) EXPECT_EQ(v, 0.0);
  }
}

TEST(Dmp, MotorValuesAreClippedToUnitRange) {
  Dmp dmp(load_profile("paper")->environment.dmp);
  std::vector<double> big(12, 0.0), one(12, 0.0);
  big[0] = 7.5;
  one[0] = 1.0;
  big[5] = -3.0;
  one[5] = -1.0;
  EXPECT_EQ(dmp.rollout(big), dmp.rollout(one));
}

// docs/model.md §2.1's integration written out with its divisions by tau, from the
// basis the Dmp tabulates: rollout() multiplies or skips them where that
// is exact, and must give these bits.
CommandTrajectory rollout_dividing_by_tau(const Dmp& dmp, const std::vector<double>& motor) {
  const DmpDef& def = dmp.def();
  const int n = def.basis_per_dof;
  CommandTrajectory out(def.steps);
  std::array<double, kDofs> y{}, v{};
  for (int k = 0; k < def.steps; ++k) {
    const double x = dmp.phase(k);
    std::vector<double> psi(n);
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double d = x - dmp.centres()[i];
      psi[i] = std::exp(-dmp.widths()[i] * d * d);
      sum += psi[i];
    }
    for (int d = 0; d < kDofs; ++d) {
      double weighted = 0;
      for (int b = 0; b < n; ++b) {
        weighted += psi[b] * (std::clamp(motor[d * n + b], -1.0, 1.0) * def.weight_scale);
      }
      const double f = x * weighted / sum;  // goal 0: the front term is x
      const double a = def.alpha_y * (def.beta_y * (0.0 - y[d]) - v[d]) + f;
      v[d] = v[d] + a / def.tau * def.dt;
      y[d] = y[d] + v[d] / def.tau * def.dt;
      out[k][d] = y[d];
    }
  }
  return out;
}

TEST(Dmp, EveryTauGivesTheBitsOfDividingByIt) {
  // 1 (both profiles) is skipped, powers of two are multiplied by their
  // inverse, anything else divides, and so do 2^1023, whose inverse is
  // subnormal, and 2^-1070, whose inverse overflows. 2^1000 makes a / tau
  // subnormal; tiny taus make every output NaN.
  for (double tau : {1.0, 2.0, 0.5, 0.25, 4.0, 0.75, 1.1, 3.0, 0x1p1000, 0x1p1023, 0x1p-60,
                     0x1p-1070}) {
    DmpDef def = load_profile("paper")->environment.dmp;
    def.tau = tau;
    const Dmp dmp(def);
    const CommandTrajectory got = dmp.rollout(kReference);
    const CommandTrajectory want = rollout_dividing_by_tau(dmp, kReference);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      for (int d = 0; d < kDofs; ++d) {
        // Bit for bit, NaN included (a tiny tau makes every output NaN).
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got[k][d]), std::bit_cast<std::uint64_t>(want[k][d]))
            << "tau " << tau << " step " << k << " dof " << d;
      }
    }
  }
}

}  // namespace
}  // namespace tooluse::sim
