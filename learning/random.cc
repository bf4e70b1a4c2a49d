#include "learning/random.h"

#include <sstream>

#include "core/error.h"

namespace tooluse::learning {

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
