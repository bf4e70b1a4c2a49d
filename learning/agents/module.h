#pragma once
// A module (docs/model.md §4.1): a sensorimotor model from an input space to an
// output space and the interest model that picks its goals.
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "learning/agents/module_model.h"
#include "learning/agents/plugins.h"
#include "learning/interest/interest_model.h"
#include "learning/models/lwlr_model.h"
#include "learning/models/nearest_neighbour_model.h"

namespace tooluse::learning {

struct Module {
  // `ties`, `clip_noise`: the model's tie and noise rules (NearestNeighbourModel).
  // `noise`: whether its inverses add exploration noise; unset: when the
  // input is the motor space (the study's rule: noise once, at the bottom).
  // `inputs`: the store of the input values it shares with the modules that
  // read the same space (null: its own). `kind`: which model it learns with.
  Module(std::string name, SpaceDef input, SpaceDef output, std::unique_ptr<InterestModel> interest,
         TieBreaker ties, bool clip_noise = true, std::optional<bool> noise = std::nullopt,
         std::shared_ptr<InputRows> inputs = nullptr, ModuleModel kind = {});

  std::string name;
  // The nearest-neighbour model, which the agents read directly (its pairs,
  // its links to the module below: HierarchicalAgent::produce()); a module
  // with model = "lwlr" keeps it empty and learns with `lwlr` instead.
  NearestNeighbourModel model;
  std::unique_ptr<LwlrModel> lwlr;
  // A plug-in model (plugins.h): `model` keeps the pairs, the plug-in
  // answers the inverses.
  std::shared_ptr<PluginModel> plugin;
  std::unique_ptr<InterestModel> interest;

  const SpaceDef& input() const { return model.input(); }
  const SpaceDef& output() const { return model.output(); }
  // Whether the nearest-neighbour model answers (links between modules
  // serve only between two such).
  bool nearest_neighbour() const { return !lwlr && !plugin; }

  // What an agent asks of the module's model, whichever it is.
  std::size_t size() const { return lwlr ? lwlr->size() : model.size(); }
  bool explores() const { return model.explores(); }
  void set_noise_fraction(double fraction) {
    model.set_noise_fraction(fraction);
    if (lwlr) lwlr->set_noise_fraction(fraction);
  }
  // Distance from `point` to the nearest stored output; nullopt when empty.
  std::optional<double> nearest_output_distance(std::span<const double> point) const {
    return lwlr ? lwlr->nearest_output_distance(point) : model.nearest_output_distance(point);
  }
  // An input for `goal`, with the module's noise (NearestNeighbourModel::inverse(),
  // LwlrModel::inverse()); `drawn`: the goal was drawn at random.
  void inverse(std::span<const double> goal, Random& random, std::vector<double>& x,
               bool drawn) const {
    if (plugin && model.size() > 0) {  // before its first pair: the built-in's draw
      x.resize(static_cast<std::size_t>(input().size));
      plugin->infer(goal, x);
    } else if (lwlr) {
      lwlr->inverse(goal, random, x);
    } else {
      model.inverse(goal, random, x, drawn);
    }
  }
};

// True when `values` differs from `rest` by more than 1e-9 in some dimension
// (docs/model.md §4.6: "left its rest value").
bool left_rest(std::span<const double> values, std::span<const double> rest);

}  // namespace tooluse::learning
