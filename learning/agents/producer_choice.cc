#include "learning/agents/producer_choice.h"

#include <limits>

#include "core/named_values.h"
#include "learning/agents/module_choice.h"

namespace tooluse::learning {

namespace {

constexpr core::NamedValue<ProducerChoice> kNames[] = {
    {"interest", ProducerChoice::interest},
    {"competence", ProducerChoice::competence},
    {"global-interest", ProducerChoice::global_interest},
    {"random", ProducerChoice::random},
};

double competence_near(const Module& m, std::span<const double> point) {
  auto d = m.nearest_output_distance(point);
  return d ? -*d : -std::numeric_limits<double>::infinity();
}

}  // namespace

std::string_view to_string(ProducerChoice c) {
  return core::name_of(std::span<const core::NamedValue<ProducerChoice>>(kNames), c);
}

ProducerChoice parse_producer_choice(std::string_view name) {
  return core::parse_named(std::span<const core::NamedValue<ProducerChoice>>(kNames), name,
                           "choice rule");
}

int choose_producer(ProducerChoice choice, double epsilon, ChoiceTies ties,
                    std::span<const Module* const> candidates, std::span<const double> point,
                    Random& random) {
  const int n = static_cast<int>(candidates.size());
  std::vector<double> v(candidates.size());
  switch (choice) {
    case ProducerChoice::random:
      return random.index(n);
    case ProducerChoice::global_interest:
      if (random.uniform01() < epsilon) return random.index(n);
      for (int i = 0; i < n; ++i) v[i] = candidates[i]->interest->interest();
      return choose_module(ModuleChoice::epsilon_prop, v, ties, random, epsilon);
    case ProducerChoice::interest:
      if (random.uniform01() < epsilon) return random.index(n);
      for (int i = 0; i < n; ++i) v[i] = candidates[i]->interest->local_interest(point);
      return argmax(v, ties, random);
    case ProducerChoice::competence:
      for (int i = 0; i < n; ++i) v[i] = competence_near(*candidates[i], point);
      return argmax(v, ties, random);
  }
  return 0;
}

}  // namespace tooluse::learning
