#include "learning/experiment/trial.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <istream>
#include <ostream>

#include "core/error.h"
#include "core/toml_canonical.h"
#include "learning/experiment/checkpoint.h"
#include "learning/agents/flat_agent.h"
#include "learning/agents/hierarchical_agent.h"
#include "learning/evaluation/competence_evaluation.h"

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
  if (rules.learning_rule.empty()) rules.learning_rule = condition.learning.rule;
  if (rules.interest.empty()) rules.interest = condition.learning.interest;
  LearningParams p = resolve_learning_params(profile, rules);
  apply_knobs(condition.learning, p);
  return p;
}

// The run's options as config.json records them: null where unset.
nlohmann::json options_json(const RuleOptions& o) {
  auto text = [](const std::string& v) { return v.empty() ? nlohmann::json() : nlohmann::json(v); };
  return {{"learning_rule", text(o.learning_rule)},
          {"interest", text(o.interest)},
          {"neighbour_ties", text(o.neighbour_ties)},
          {"choice_ties", text(o.choice_ties)},
          {"motor_clip", text(o.motor_clip)},
          {"competence_floor",
           o.competence_floor ? nlohmann::json(*o.competence_floor) : nlohmann::json()}};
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

namespace {
// Every plug-in names a module of the condition that can take it.
void check_plugins(const Plugins& plugins, const Condition& condition) {
  const ModuleGraph& g = *condition.graph;
  const bool flat = condition.kind == AgentKind::flat;
  std::string known;
  for (const ModuleSpec& m : g.modules) known += (known.empty() ? "" : ", ") + (flat ? "flat" : m.name);
  auto find = [&](const std::string& name, const char* what) -> const ModuleSpec& {
    for (const ModuleSpec& m : g.modules) {
      if ((flat ? std::string("flat") : m.name) == name) return m;
    }
    throw core::InputError(std::string(what) + ": condition '" + condition.name +
                           "' has no module '" + name + "' (its modules: " + known + ")");
  };
  for (const auto& [name, model] : plugins.models) {
    const ModuleSpec& m = find(name, "models");
    if (flat && condition.flat_goals == FlatGoals::none) {
      throw core::InputError("models: condition '" + condition.name +
                             "' babbles motor commands and asks no model: nothing to plug in");
    }
    if (m.model.kind != ModelKind::nn) {
      throw core::InputError("models: module '" + name + "' of condition '" + condition.name +
                             "' learns with model = \"" + std::string(to_string(m.model.kind)) +
                             "\"; a plug-in model stands for a nearest-neighbour one");
    }
  }
  for (const auto& [name, interest] : plugins.interests) {
    find(name, "interests");
    if (flat) {
      throw core::InputError("interests: condition '" + condition.name +
                             "' is flat: no module choice reads an interest (a plug-in "
                             "interest stands for a module's in a hierarchy)");
    }
  }
}

// The stream of the scene's own draws (mix_seed's streams 0.. are the modules').
constexpr std::uint64_t kSceneStream = 0x5343454e45;  // "SCENE"
}  // namespace

Trial::Trial(const TrialConfig& config)
    : config_(config),
      given_rules_(config.rules),
      condition_((validate(config), learning::condition(config.condition))),
      env_(sim::load_profile(config.profile), sim::parse_engine_kind(config.engine),
           contact_of(config)),
      params_(resolve_params(env_.profile(), condition_, config_.rules)),
      random_(config.seed) {
  if (env_.contact()) config_.contact = std::string(sim::to_string(*env_.contact()));
  check_plugins(config_.plugins, condition_);
  const bool classic = env_.profile().scene.classic;
  if (classic) {
    exploration_.emplace(env_.profile().environment, env_.layout(), params_.exploration_steps);
  }
  tables_.study_spaces = classic;
  // A scene that draws (distractors' walks, noise) has a stream of its own,
  // derived from the trial's seed: the learners' draws stay what they are.
  env_.seed(mix_seed(config_.seed, kSceneStream));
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
        params_.motor_clip == MotorClip::inverse, m.noise, params_.exploration_noise,
        params_.sagg_riac, m.model, config_.plugins);
  } else {
    agent_ = std::make_unique<HierarchicalAgent>(condition_, params_, env_.motor_dims(),
                                                 env_.layout(), rest_sensory_, config_.seed,
                                                 config_.plugins);
    for (std::size_t k = 0; k < g.modules.size(); ++k) {
      if (g.producers[k].size() < 2) continue;
      for (int j : g.producers[k]) tables_.choice_names.push_back(g.modules[j].input);
      const auto& agent = static_cast<const HierarchicalAgent&>(*agent_);
      choice_dims_ = std::max(choice_dims_, agent.module(static_cast<int>(k)).input().size);
      break;
    }
  }
  if (exploration_) {
    for (int s = 0; s < ExplorationMeasure::kSpaces; ++s) tables_.totals[s] = exploration_->total(s);
  }
  goal_grids_ = goal_space_grids(condition_, env_.layout(), env_.motor_dims(), classic);
  for (const GoalSpaceGrid& g : goal_grids_) {
    tables_.goal_spaces.push_back(g.space.name);
    tables_.goal_totals.push_back(g.grid.total());
  }
}

Trial::~Trial() = default;

void Trial::evaluate(const EvaluationPlan& plan) {
  // The exploit rule asks a module's own model the way the library knows
  // its models; it cannot ask a plug-in.
  if (!config_.plugins.models.empty() &&
      std::find(plan.rules.begin(), plan.rules.end(), AnswerRule::exploit) != plan.rules.end()) {
    throw core::InputError("module '" + config_.plugins.models.begin()->first +
                           "' has a plug-in model, which the exploit answer to test goals "
                           "cannot ask: use --answer dataset");
  }
  evaluation_ = std::make_unique<CompetenceEvaluation>(plan, condition_, env_, *agent_,
                                                       config_.iterations);
}

nlohmann::json Trial::resolved_json() const {
  nlohmann::json j;
  const bool hierarchical = condition_.kind == AgentKind::hierarchical;
  const bool chooses = hierarchical && !condition_.graph->choice_space().empty();
  const bool sagg = !hierarchical && condition_.flat_goals == FlatGoals::sagg_riac;
  const sim::Profile& profile = env_.profile();
  j["profile"] = profile.name;
  // Every value of the profile, so that the folder alone says which
  // environment and learning defaults ran (two files of one name differ).
  j["profile_values"] = core::canonical_json(*profile.document);
  j["condition"] = condition_.name;
  j["condition_description"] = condition_.description;
  j["engine"] = std::string(sim::to_string(env_.engine()));
  j["contact"] = config_.contact.empty() ? nlohmann::json() : nlohmann::json(config_.contact);
  // The rules in force, then the run's options as given: with the profile's
  // values they are the setting a sweep's flags chose, apart from what the
  // condition's own [learning] keys decide.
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
  j["rule_options"] = options_json(given_rules_);
  j["exploration_steps"] = params_.exploration_steps;
  j["goal_space"] = hierarchical ? nlohmann::json() : nlohmann::json(condition_.flat_space);
  j["module_choice"] = hierarchical
                           ? nlohmann::json(std::string(to_string(condition_.module_choice)))
                           : nlohmann::json();
  j["tool_choice"] =
      chooses ? nlohmann::json(std::string(to_string(condition_.choice))) : nlohmann::json();
  // What ran, resolved, for a built-in as for a user's file: the folder
  // alone says it, and the report tells two conditions of one name apart.
  if (!condition_.builtin) j["condition_file"] = condition_.file;
  static const char* goals[] = {"motor-babbling", "random", "sagg-riac"};
  j["goals"] = hierarchical ? nlohmann::json()
                            : nlohmann::json(goals[static_cast<int>(condition_.flat_goals)]);
  j["architecture"] = to_json(*condition_.graph, env_.layout(), env_.motor_dims());
  j["module_epsilon"] = hierarchical ? nlohmann::json(condition_.module_epsilon) : nlohmann::json();
  j["choice_epsilon"] = chooses ? nlohmann::json(condition_.choice_epsilon) : nlohmann::json();
  j["condition_learning"] = to_json(condition_.learning);
  // The learners' knobs in force (docs/experiments.md): null where the
  // condition has no such part.
  j["exploration_noise"] = params_.exploration_noise;
  j["deviation_neighbours"] =
      hierarchical ? nlohmann::json(params_.deviation_neighbours) : nlohmann::json();
  j["local_interest_neighbours"] =
      hierarchical ? nlohmann::json(params_.local_interest_neighbours) : nlohmann::json();
  j["sagg_riac"] = sagg ? nlohmann::json{{"split_size", params_.sagg_riac.max_goals_per_leaf},
                                         {"max_depth", params_.sagg_riac.max_depth},
                                         {"progress_window", params_.sagg_riac.progress_goals},
                                         {"split_candidates",
                                          params_.sagg_riac.random_split_values},
                                         {"temperature", params_.sagg_riac.temperature}}
                        : nlohmann::json();
  j["bootstrap_iterations"] = bootstrap();
  j["exploration_grids"] = to_json(goal_grids_);
  // Only with plug-ins: the built-ins' configurations stay what they were.
  if (!config_.plugins.empty()) {
    nlohmann::json models = nlohmann::json::object(), interests = nlohmann::json::object();
    for (const auto& [name, model] : config_.plugins.models) models[name] = model->description();
    for (const auto& [name, i] : config_.plugins.interests) interests[name] = i->description();
    j["plugins"] = {{"models", models}, {"interests", interests}};
  }
  j["condition_fingerprint"] = condition_fingerprint(j);
  j["iterations"] = config_.iterations;
  j["seed"] = config_.seed;
  j["measure_every"] = config_.measure_every;
  return j;
}

std::string condition_fingerprint(const nlohmann::json& config) {
  nlohmann::json c = nlohmann::json::object();
  const nlohmann::json& arch = config.at("architecture");
  c["modules"] = arch.at("modules");
  c["choice_space"] = arch.at("choice_space");
  for (const char* key : kConditionKeys) c[key] = config.at(key);
  // A condition with plug-ins is another condition (absent otherwise, so
  // the fingerprints of runs without are what they were).
  if (config.contains("plugins")) c["plugins"] = config["plugins"];
  const nlohmann::json& own = config.at("condition_learning");
  for (const char* key : {"rule", "interest", "interest_window"}) {
    c[key] = own.contains(key) ? own[key] : nlohmann::json();
  }
  return fingerprint(c.dump());  // the compact text, keys sorted
}

void Trial::step() {
  const Production& p = produce();
  env_.execute(p.motor, false, outcome_);
  perceive(p.motor, outcome_.sensory, outcome_.final);
}

const Production& Trial::produce() {
  IterationRecord& r = record_;
  r.bootstrap = completed_ < bootstrap();
  r.iteration = r.bootstrap ? completed_ + 1 : completed_ - bootstrap() + 1;
  agent_->produce(r.bootstrap, random_, r.production);
  produced_ = true;
  return r.production;
}

void Trial::perceive(std::span<const double> motor, std::span<const double> sensory,
                     const sim::FinalState& final) {
  if (!produced_) throw std::logic_error("Trial::perceive() without produce()");
  produced_ = false;
  IterationRecord& r = record_;
  // A caller may have executed another command than the one produced: the
  // record (and what the models learn) is what was executed.
  if (motor.data() != r.production.motor.data()) {
    r.production.motor.assign(motor.begin(), motor.end());
  }
  r.sensory.assign(sensory.begin(), sensory.end());
  r.final = final;
  agent_->perceive(r.production, r.sensory, r.bootstrap, random_);
  measure(r, false);
}

void Trial::replay(const IterationRecord& r) {
  const bool in_bootstrap = completed_ < bootstrap();
  const std::int64_t iteration = in_bootstrap ? completed_ + 1 : completed_ - bootstrap() + 1;
  if (r.bootstrap != in_bootstrap || r.iteration != iteration) {
    throw core::InputError("checkpoint: the dataset log is out of order at iteration " +
                           std::to_string(completed_ + 1));
  }
  agent_->replay(r.production, r.sensory, r.bootstrap);
  record_ = r;
  measure(r, true);
}

void Trial::measure(const IterationRecord& r, bool replaying) {
  // Without a bootstrap, iteration 0's rows (nothing reached, no interest
  // yet) come before the first iteration is counted.
  if (completed_ == 0 && bootstrap() == 0) {
    measure_rows(0, replaying);
    if (evaluation_) evaluation_->reached(0);
  }
  ++completed_;
  if (evaluation_) evaluation_->observe(r.production.motor, r.sensory);
  if (exploration_) exploration_->observe(r.final, r.sensory);
  for (GoalSpaceGrid& g : goal_grids_) {
    g.grid.observe(g.space.values(r.production.motor, r.sensory, scratch_));
  }
  const std::int64_t main_iteration = r.bootstrap ? 0 : r.iteration;
  // The behaviours and the sphere's moves are the classic scene's measures.
  const bool classic = exploration_.has_value();
  if (classic) behaviour_.observe(r.final);
  const bool window_end = r.bootstrap ? r.iteration == bootstrap()
                                      : (r.iteration % BehaviourMeasure::kWindow == 0 ||
                                         r.iteration == config_.iterations);
  if (classic && window_end) {
    tables_.behaviours.push_back({r.bootstrap, r.iteration, behaviour_.counts()});
    behaviour_.reset();
  }
  const sim::Vec2 rest = env_.profile().environment.sphere.rest;
  if (classic &&
      (std::abs(r.final.sphere.x - rest.x) > 1e-9 || std::abs(r.final.sphere.y - rest.y) > 1e-9)) {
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
  const bool end_of_bootstrap = r.bootstrap && r.iteration == bootstrap();
  if (end_of_bootstrap) {
    measure_rows(0, replaying);
    if (evaluation_) evaluation_->reached(0);
  } else if (!r.bootstrap) {
    const bool exploration_row =
        main_iteration % config_.measure_every == 0 || main_iteration == config_.iterations;
    if (exploration_row) push_exploration_row(main_iteration);
    if (main_iteration % kInterestEvery == 0 || main_iteration == config_.iterations) {
      push_interest_row(main_iteration, replaying);
    }
    if (evaluation_) evaluation_->reached(main_iteration);
  }
}

void Trial::measure_rows(std::int64_t main_iteration, bool replaying) {
  push_exploration_row(main_iteration);
  push_interest_row(main_iteration, replaying);
}

void Trial::push_exploration_row(std::int64_t main_iteration) {
  ExplorationRow row{main_iteration, {}, {}};
  if (exploration_) {
    for (int s = 0; s < ExplorationMeasure::kSpaces; ++s) row.cells[s] = exploration_->cells(s);
  }
  for (const GoalSpaceGrid& g : goal_grids_) row.goal_cells.push_back(g.grid.cells());
  tables_.exploration.push_back(std::move(row));
}

void Trial::push_interest_row(std::int64_t main_iteration, bool replaying) {
  // Interests are derived state: a replay restores their rows from the
  // snapshot instead.
  if (condition_.kind != AgentKind::hierarchical || replaying) return;
  InterestRow row{main_iteration, {}};
  agent_->interests(row.interests);
  tables_.interests.push_back(std::move(row));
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
  if (env_.profile().scene.random()) {
    // The scene's stream, where the next movement draws from (after the
    // agent's state, so the classic scene's snapshots are as they were).
    const std::string es = env_.random_state();
    const std::uint64_t en = es.size();
    write_pod(out, &en, sizeof en);
    out.write(es.data(), static_cast<std::streamsize>(en));
  }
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
  if (env_.profile().scene.random()) {
    std::uint64_t en = 0;
    read_pod(in, &en, sizeof en);
    if (en > (1u << 20)) throw core::InputError("checkpoint: bad scene random state");
    std::string es(en, '\0');
    read_pod(in, es.data(), en);
    env_.set_random_state(es);
  }
}

}  // namespace tooluse::learning
