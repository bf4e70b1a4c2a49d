#include "learning/agents/module.h"

#include <cmath>

namespace tooluse::learning {

Module::Module(std::string name_, SpaceDef input, SpaceDef output,
               std::unique_ptr<InterestModel> interest_, TieBreaker ties, bool clip_noise,
               std::optional<bool> noise, std::shared_ptr<InputRows> inputs, ModuleModel kind)
    : name(std::move(name_)),
      model(input, output, /*explore=*/noise.value_or(input.motor), ties, clip_noise,
            std::move(inputs)),
      interest(std::move(interest_)) {
  if (kind.kind == ModelKind::lwlr) {
    lwlr = std::make_unique<LwlrModel>(std::move(input), std::move(output), model.explores(),
                                       kind.k, kind.sigma, clip_noise);
  }
}

bool left_rest(std::span<const double> values, std::span<const double> rest) {
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (std::abs(values[j] - rest[j]) > 1e-9) return true;
  }
  return false;
}

}  // namespace tooluse::learning
