#include "learning/models/random.h"

#include <sstream>

#include "core/error.h"

namespace tooluse::learning {

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

void Random::uniform_in(std::span<const sim::Interval> box, std::vector<double>& out) {
  out.resize(box.size());
  for (std::size_t j = 0; j < box.size(); ++j) out[j] = uniform(box[j].min, box[j].max);
}

std::string Random::save() const {
  std::ostringstream s;
  s << engine_ << "\n" << normal_;
  return s.str();
}

void Random::load(const std::string& state) {
  std::istringstream s(state);
  std::mt19937_64 engine;
  std::normal_distribution<double> normal;
  s >> engine >> normal;
  if (!s) throw core::InputError("checkpoint: malformed random state");
  engine_ = engine;
  normal_ = normal;
}

}  // namespace tooluse::learning
