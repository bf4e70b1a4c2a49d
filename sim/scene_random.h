#pragma once
// The random stream of a scene's draws (distractors' walks, a held stick's
// angle noise, sensory noise): one seeded generator and its Gaussian, whose
// state saves to text and back so that a resumed trial goes on with the
// same draws. Shared by the engines of any scene.
#include <cstdint>
#include <random>
#include <string>

namespace tooluse::sim {

class SceneRandom {
 public:
  explicit SceneRandom(std::uint64_t seed = 0) : engine_(seed) {}

  void seed(std::uint64_t seed);
  std::string state() const;
  void set_state(const std::string& state);  // throws InputError if malformed

  double gaussian() { return normal_(engine_); }
  // Uniform in [0, width).
  double uniform(double width) { return std::uniform_real_distribution<double>(0.0, width)(engine_); }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace tooluse::sim
