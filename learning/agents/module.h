#pragma once
// A module (docs/model.md §4.1): a sensorimotor model from an input space to an
// output space and the interest model that picks its goals.
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "learning/interest/interest_model.h"
#include "learning/models/nearest_neighbour_model.h"

namespace tooluse::learning {

struct Module {
  // `ties`, `clip_noise`: the model's tie and noise rules (NearestNeighbourModel).
  // `noise`: whether its inverses add exploration noise; unset: when the
  // input is the motor space (the study's rule: noise once, at the bottom).
  // `inputs`: the store of the input values it shares with the modules that
  // read the same space (null: its own).
  Module(std::string name, SpaceDef input, SpaceDef output, std::unique_ptr<InterestModel> interest,
         TieBreaker ties, bool clip_noise = true, std::optional<bool> noise = std::nullopt,
         std::shared_ptr<InputRows> inputs = nullptr);

  std::string name;  // "mod1".."mod6", or "flat"
  NearestNeighbourModel model;
  std::unique_ptr<InterestModel> interest;

  const SpaceDef& input() const { return model.input(); }
  const SpaceDef& output() const { return model.output(); }
};

// True when `values` differs from `rest` by more than 1e-9 in some dimension
// (docs/model.md §4.6: "left its rest value").
bool left_rest(std::span<const double> values, std::span<const double> rest);

}  // namespace tooluse::learning
