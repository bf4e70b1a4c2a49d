#include "learning/experiment/trial.h"

#include <cmath>
#include <istream>
#include <ostream>

#include "core/error.h"
#include "learning/agents/flat_agent.h"
#include "learning/agents/hierarchical_agent.h"

namespace tooluse::learning {

namespace {

std::optional<sim::ContactMode> contact_of(const TrialConfig& c) {
  if (c.contact.empty()) return std::nullopt;
  return sim::parse_contact_mode(c.contact);
}

void write_pod(std::ostream& out, const void* p, std::size_t n) {
  out.write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
}
void read_pod(std::istream& in, void* p, std::size_t n) {
  in.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
  if (!in) throw core::InputError("checkpoint: truncated trial state");
}

// The profile's learning parameters under the condition's own defaults,
// under the run's options; `rules` is completed with the values in force.
LearningParams resolve_params(const sim::Profile& profile, const Condition& condition,
                              RuleOptions& rules) {
  if (rules.learning_rule.empty()) rules.learning_rule = condition.learning_rule;
  if (rules.interest.empty()) rules.interest = condition.interest;
  LearningParams p = resolve_learning_params(profile, rules);
  if (condition.interest_window) {
    (p.interest == InterestMeasure::progress ? p.progress_window : p.deviation_window) =
        *condition.interest_window;
  }
  return p;
}

}  // namespace

void validate(const TrialConfig& c) {
  if (c.iterations <= 0) {
    throw core::InputError("--iterations must be positive (got " + std::to_string(c.iterations) +
                           ")");
  }
  if (c.measure_every <= 0) {
    throw core::InputError("--measure-every must be positive (got " +
                           std::to_string(c.measure_every) + ")");
  }
  learning::condition(c.condition);
  validate(c.rules);
}

Trial::Trial(const TrialConfig& config)
    : config_(config),
      condition_((validate(config), learning::condition(config.condition))),
      env_(sim::load_profile(config.profile), sim::parse_engine_kind(config.engine),
           contact_of(config)),
      params_(resolve_params(env_.profile(), condition_, config_.rules)),
      random_(config.seed),
      exploration_(env_.profile().environment, env_.layout(), params_.exploration_steps) {
  if (env_.contact()) config_.contact = std::string(sim::to_string(*env_.contact()));
  // The rest values of docs/model.md §4.6: what the zero motor command yields.
  std::vector<double> zero(env_.motor_dims(), 0.0);
  rest_sensory_ = env_.execute(zero).sensory;
  const ModuleGraph& g = *condition_.graph;
  if (condition_.kind == AgentKind::flat) {
    check_against(g, env_.layout(), env_.motor_dims());
    const ModuleSpec& m = g.modules.front();
    agent_ = std::make_unique<FlatAgent>(
        condition_.flat_goals,
        resolve_space(g, env_.layout(), env_.motor_dims(), condition_.flat_space, m.line),
        env_.motor_dims(), TieBreaker(params_.neighbour_ties, mix_seed(config_.seed, 0)),
        params_.motor_clip == MotorClip::inverse, m.noise);
  } else {
    agent_ = std::make_unique<HierarchicalAgent>(condition_, params_, env_.motor_dims(),
                                                 env_.layout(), rest_sensory_, config_.seed);
    for (std::size_t k = 0; k < g.modules.size(); ++k) {
      if (g.producers[k].size() < 2) continue;
      for (int j : g.producers[k]) tables_.choice_names.push_back(g.modules[j].input);
      const auto& agent = static_cast<const HierarchicalAgent&>(*agent_);
      choice_dims_ = std::max(choice_dims_, agent.module(static_cast<int>(k)).input().size);
      break;
    }
  }
  for (int s = 0; s < ExplorationMeasure::kSpaces; ++s) tables_.totals[s] = exploration_.total(s);
}

nlohmann::json Trial::resolved_json() const {
  nlohmann::json j;
  const bool hierarchical = condition_.kind == AgentKind::hierarchical;
  const bool chooses = hierarchical && !condition_.graph->choice_space().empty();
  j["profile"] = env_.profile().name;
  j["condition"] = condition_.name;
  j["condition_description"] = condition_.description;
  j["engine"] = std::string(sim::to_string(env_.engine()));
  j["contact"] = config_.contact.empty() ? nlohmann::json() : nlohmann::json(config_.contact);
  j["learning_rule"] = config_.rules.learning_rule;
  j["interest"] = config_.rules.interest;
  j["interest_window"] = params_.window();
  // Only the deviation measure has a floor.
  j["competence_floor"] = params_.interest == InterestMeasure::deviation
                              ? nlohmann::json(params_.competence_floor)
                              : nlohmann::json();
  j["neighbour_ties"] = config_.rules.neighbour_ties;
  j["choice_ties"] = config_.rules.choice_ties;
  j["motor_clip"] = config_.rules.motor_clip;
  j["exploration_steps"] = params_.exploration_steps;
  j["goal_space"] = hierarchical ? nlohmann::json() : nlohmann::json(condition_.flat_space);
  j["module_choice"] = hierarchical
                           ? nlohmann::json(std::string(to_string(condition_.module_choice)))
                           : nlohmann::json();
  j["tool_choice"] =
      chooses ? nlohmann::json(std::string(to_string(condition_.choice))) : nlohmann::json();
  if (!condition_.builtin) {
    // A condition from a user's file: what ran, resolved, so that the run
    // folder alone says it (the built-ins' names say it, and their
    // config.json keeps the keys it always had).
    j["condition_file"] = condition_.file;
    static const char* goals[] = {"motor-babbling", "random", "sagg-riac"};
    j["goals"] = hierarchical ? nlohmann::json()
                              : nlohmann::json(goals[static_cast<int>(condition_.flat_goals)]);
    j["architecture"] = to_json(*condition_.graph, env_.layout(), env_.motor_dims());
    j["module_epsilon"] = hierarchical ? nlohmann::json(condition_.module_epsilon) : nlohmann::json();
    j["choice_epsilon"] = chooses ? nlohmann::json(condition_.choice_epsilon) : nlohmann::json();
  }
  j["bootstrap_iterations"] = kBootstrap;
  j["iterations"] = config_.iterations;
  j["seed"] = config_.seed;
  j["measure_every"] = config_.measure_every;
  return j;
}

void Trial::step() {
  IterationRecord& r = record_;
  r.bootstrap = completed_ < kBootstrap;
  r.iteration = r.bootstrap ? completed_ + 1 : completed_ - kBootstrap + 1;
  agent_->produce(r.bootstrap, random_, r.production);
  env_.execute(r.production.motor, false, outcome_);
  r.sensory = outcome_.sensory;
  r.final = outcome_.final;
  agent_->perceive(r.production, r.sensory, r.bootstrap, random_);
  measure(r, false);
}

void Trial::replay(const IterationRecord& r) {
  const bool bootstrap = completed_ < kBootstrap;
  const std::int64_t iteration = bootstrap ? completed_ + 1 : completed_ - kBootstrap + 1;
  if (r.bootstrap != bootstrap || r.iteration != iteration) {
    throw core::InputError("checkpoint: the dataset log is out of order at iteration " +
                           std::to_string(completed_ + 1));
  }
  agent_->replay(r.production, r.sensory, r.bootstrap);
  record_ = r;
  measure(r, true);
}

void Trial::measure(const IterationRecord& r, bool replaying) {
  ++completed_;
  exploration_.observe(r.final, r.sensory);
  behaviour_.observe(r.final);
  const std::int64_t main_iteration = r.bootstrap ? 0 : r.iteration;
  const bool window_end = r.bootstrap ? r.iteration == kBootstrap
                                      : (r.iteration % BehaviourMeasure::kWindow == 0 ||
                                         r.iteration == config_.iterations);
  if (window_end) {
    tables_.behaviours.push_back({r.bootstrap, r.iteration, behaviour_.counts()});
    behaviour_.reset();
  }
  const sim::Vec2 rest = env_.profile().environment.sphere.rest;
  if (std::abs(r.final.sphere.x - rest.x) > 1e-9 || std::abs(r.final.sphere.y - rest.y) > 1e-9) {
    tables_.sphere_positions.push_back(
        {r.bootstrap, r.iteration, r.final.sphere.x, r.final.sphere.y, r.final.box});
  }
  const bool hierarchical = condition_.kind == AgentKind::hierarchical;
  if (!r.bootstrap) {
    if (hierarchical) tables_.babbling.push_back(static_cast<std::int8_t>(r.production.babbling));
    if (r.production.choice >= 0) {
      tables_.choices.push_back({r.iteration, r.production.choice, r.production.choice_point});
    }
  }
  const bool end_of_bootstrap = r.bootstrap && r.iteration == kBootstrap;
  if (end_of_bootstrap || (!r.bootstrap && (main_iteration % config_.measure_every == 0 ||
                                            main_iteration == config_.iterations))) {
    ExplorationRow row{main_iteration, {}};
    for (int s = 0; s < ExplorationMeasure::kSpaces; ++s) row.cells[s] = exploration_.cells(s);
    tables_.exploration.push_back(row);
  }
  // Interests are derived state: a replay restores their rows from the
  // snapshot instead.
  if (hierarchical && !replaying &&
      (end_of_bootstrap || (!r.bootstrap && (main_iteration % kInterestEvery == 0 ||
                                             main_iteration == config_.iterations)))) {
    InterestRow row{main_iteration, {}};
    agent_->interests(row.interests);
    tables_.interests.push_back(std::move(row));
  }
}

void Trial::save_state(std::ostream& out) const {
  write_pod(out, &completed_, sizeof completed_);
  const std::string rs = random_.save();
  const std::uint64_t n = rs.size();
  write_pod(out, &n, sizeof n);
  out.write(rs.data(), static_cast<std::streamsize>(n));
  const std::uint64_t rows = tables_.interests.size();
  write_pod(out, &rows, sizeof rows);
  for (const InterestRow& row : tables_.interests) {
    write_pod(out, &row.iteration, sizeof row.iteration);
    write_pod(out, row.interests.data(), row.interests.size() * sizeof(double));
  }
  agent_->save(out);
}

void Trial::load_state(std::istream& in) {
  std::int64_t completed = 0;
  read_pod(in, &completed, sizeof completed);
  if (completed != completed_) {
    throw core::InputError("checkpoint: snapshot is at iteration " + std::to_string(completed) +
                           " but the dataset log replays to " + std::to_string(completed_));
  }
  std::uint64_t n = 0;
  read_pod(in, &n, sizeof n);
  if (n > (1u << 20)) throw core::InputError("checkpoint: bad random state");
  std::string rs(n, '\0');
  read_pod(in, rs.data(), n);
  random_.load(rs);
  std::uint64_t rows = 0;
  read_pod(in, &rows, sizeof rows);
  const std::size_t width = agent_->module_names().size();
  if (rows > std::uint64_t(total()) + 2) throw core::InputError("checkpoint: bad interest rows");
  tables_.interests.clear();
  for (std::uint64_t i = 0; i < rows; ++i) {
    InterestRow row;
    row.interests.resize(width);
    read_pod(in, &row.iteration, sizeof row.iteration);
    read_pod(in, row.interests.data(), width * sizeof(double));
    tables_.interests.push_back(std::move(row));
  }
  agent_->load(in);
}

}  // namespace tooluse::learning
