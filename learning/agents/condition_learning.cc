#include "learning/agents/condition_learning.h"

#include <cmath>

#include "core/error.h"

namespace tooluse::learning {

namespace {

std::optional<int> optional_integer(core::TableReader& t, std::string_view key, int lo, int hi) {
  if (!t.has(key)) return std::nullopt;
  return static_cast<int>(t.integer_in(key, lo, hi));
}

}  // namespace

ConditionLearning read_condition_learning(core::TableReader& t, bool hierarchical,
                                          bool sagg_riac) {
  ConditionLearning c;
  // Checked by name, kept as written (resolved with the run's options).
  auto kept = [](auto parse) { return [parse](const std::string& s) { parse(s); return s; }; };
  if (t.has("rule")) c.rule = t.named("rule", kept(parse_learning_rule));
  if (t.has("interest")) c.interest = t.named("interest", kept(parse_interest_measure));
  c.interest_window = optional_integer(t, "interest_window", 1, 100000000);
  if (t.has("exploration_noise")) {
    const double v = t.number("exploration_noise");
    // Beyond 10 ranges a noisy command is noise alone, clipped to a corner.
    if (!(v >= 0 && v <= 10)) {
      t.fail("exploration_noise",
             "must be in [0, 10] (sigma as a fraction of each motor dimension's range; the "
             "study's is 0.01)");
    }
    c.exploration_noise = v;
  }
  c.bootstrap_iterations = optional_integer(t, "bootstrap_iterations", 0, 100000000);
  for (const char* key : {"deviation_neighbours", "local_interest_neighbours"}) {
    if (t.has(key) && !hierarchical) {
      t.fail(key, "applies to conditions with a module choice (flat conditions keep no interest)");
    }
  }
  c.deviation_neighbours = optional_integer(t, "deviation_neighbours", 1, 100000);
  c.local_interest_neighbours = optional_integer(t, "local_interest_neighbours", 1, 100000);
  if (t.has("sagg_riac")) {
    if (!sagg_riac) t.fail("sagg_riac", "applies to `goals = \"sagg-riac\"` only");
    core::TableReader s = t.table("sagg_riac");
    c.sagg_split_size = optional_integer(s, "split_size", 1, 1000000);
    c.sagg_max_depth = optional_integer(s, "max_depth", 0, 64);
    c.sagg_progress_window = optional_integer(s, "progress_window", 2, 1000000);
    c.sagg_split_candidates = optional_integer(s, "split_candidates", 1, 1000000);
    if (s.has("temperature")) c.sagg_temperature = s.positive("temperature");
    s.finish();
  }
  t.finish();
  return c;
}

void apply_knobs(const ConditionLearning& c, LearningParams& p) {
  if (c.interest_window) {
    (p.interest == InterestMeasure::progress ? p.progress_window : p.deviation_window) =
        *c.interest_window;
  }
  if (c.exploration_noise) p.exploration_noise = *c.exploration_noise;
  if (c.bootstrap_iterations) p.bootstrap_iterations = *c.bootstrap_iterations;
  if (c.deviation_neighbours) p.deviation_neighbours = *c.deviation_neighbours;
  if (c.local_interest_neighbours) p.local_interest_neighbours = *c.local_interest_neighbours;
  if (c.sagg_split_size) p.sagg_riac.max_goals_per_leaf = *c.sagg_split_size;
  if (c.sagg_max_depth) p.sagg_riac.max_depth = *c.sagg_max_depth;
  if (c.sagg_progress_window) p.sagg_riac.progress_goals = *c.sagg_progress_window;
  if (c.sagg_split_candidates) p.sagg_riac.random_split_values = *c.sagg_split_candidates;
  if (c.sagg_temperature) p.sagg_riac.temperature = *c.sagg_temperature;
}

nlohmann::json to_json(const ConditionLearning& c) {
  nlohmann::json j = nlohmann::json::object();
  auto put = [&](nlohmann::json& into, const char* key, const auto& value) {
    if (value) into[key] = *value;
  };
  if (!c.rule.empty()) j["rule"] = c.rule;
  if (!c.interest.empty()) j["interest"] = c.interest;
  put(j, "interest_window", c.interest_window);
  put(j, "exploration_noise", c.exploration_noise);
  put(j, "bootstrap_iterations", c.bootstrap_iterations);
  put(j, "deviation_neighbours", c.deviation_neighbours);
  put(j, "local_interest_neighbours", c.local_interest_neighbours);
  nlohmann::json s = nlohmann::json::object();
  put(s, "split_size", c.sagg_split_size);
  put(s, "max_depth", c.sagg_max_depth);
  put(s, "progress_window", c.sagg_progress_window);
  put(s, "split_candidates", c.sagg_split_candidates);
  put(s, "temperature", c.sagg_temperature);
  if (!s.empty()) j["sagg_riac"] = s;
  return j;
}

}  // namespace tooluse::learning
