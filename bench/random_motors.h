#pragma once
// Seeded uniform motor vectors in [-1,1]^dims, the input of the benchmarks
// (what motor babbling executes).
#include <random>
#include <vector>

namespace tooluse::bench {

inline std::vector<std::vector<double>> random_motors(int n, int dims, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<double>> m(n, std::vector<double>(dims));
  for (auto& v : m)
    for (double& x : v) x = u(rng);
  return m;
}

}  // namespace tooluse::bench
