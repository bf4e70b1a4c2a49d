#include "sim/scene_random.h"

#include <sstream>

#include "core/error.h"

namespace tooluse::sim {

void SceneRandom::seed(std::uint64_t seed) {
  engine_.seed(seed);
  normal_.reset();
}

std::string SceneRandom::state() const {
  std::ostringstream out;
  out << engine_ << ' ' << normal_;
  return out.str();
}

void SceneRandom::set_state(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 r;
  std::normal_distribution<double> n;
  in >> r >> n;
  if (!in) throw core::InputError("a scene's random state is malformed");
  engine_ = r;
  normal_ = n;
}

}  // namespace tooluse::sim
