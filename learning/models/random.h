#pragma once
// The one random source of a trial (docs/model.md §4.7, docs/architecture.md §5): a seeded engine
// and the normal distribution of the motor noise, kept together because
// libstdc++'s normal_distribution caches a spare draw, which is state that
// a checkpoint must save like the engine's.
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "sim/vec2.h"

namespace tooluse::learning {

// A seed for a derived stream: SplitMix64's finaliser of seed and stream.
// Deterministic hashing, not a draw, so deriving changes no random stream.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  double uniform01() { return std::uniform_real_distribution<double>(0.0, 1.0)(engine_); }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  // Uniform integer in [0, n).
  int index(int n) { return std::uniform_int_distribution<int>(0, n - 1)(engine_); }
  double normal() { return normal_(engine_); }
  // One uniform draw per dimension, in dimension order.
  void uniform_in(std::span<const sim::Interval> box, std::vector<double>& out);

  // The complete state (engine and distribution) as text, and back.
  std::string save() const;
  void load(const std::string& state);  // throws core::InputError if malformed

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace tooluse::learning
