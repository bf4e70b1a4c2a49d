#pragma once
// One trial (docs/model.md §5): 100 iterations of random motor babbling (or the
// condition's bootstrap_iterations), then N
// iterations of a condition, with the measures of docs/model.md §6. A trial is fully
// determined by its resolved configuration.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "learning/agents/agent.h"
#include "learning/experiment/behaviour_measure.h"
#include "learning/agents/condition.h"
#include "learning/experiment/exploration_measure.h"
#include "learning/experiment/goal_space_grids.h"
#include "learning/agents/learning_params.h"
#include "learning/agents/plugins.h"
#include "learning/models/random.h"
#include "sim/environment.h"

namespace tooluse::learning {

class CompetenceEvaluation;
struct EvaluationPlan;

struct TrialConfig {
  std::string profile = "paper";  // name or path
  std::string condition = "H1";
  std::string engine = "analytic";
  std::string contact;          // "" = none for analytic, kinematic for box2d
  RuleOptions rules;            // unset: the profile's [learning] defaults
  std::int64_t iterations = 0;  // N, after the bootstrap
  std::uint64_t seed = 0;
  std::int64_t measure_every = 5000;  // exploration rows
  // A researcher's own models and interests for some modules, by name
  // (learning/agents/plugins.h); config.json records what they are.
  Plugins plugins;
};

// Throws core::InputError on bad values (N <= 0, measure_every <= 0, names,
// rules).
void validate(const TrialConfig& c);

// One iteration as it happened: the dataset log's record.
struct IterationRecord {
  bool bootstrap = true;
  std::int64_t iteration = 0;  // 1..100 in the bootstrap, 1..N after
  Production production;
  std::vector<double> sensory;
  sim::FinalState final;
};

struct ExplorationRow {
  std::int64_t iteration = 0;
  std::array<int, ExplorationMeasure::kSpaces> cells{};
  std::vector<std::int64_t> goal_cells;  // per goal-space grid (TrialTables::goal_spaces)
};
struct BehaviourRow {
  bool bootstrap = false;
  std::int64_t iteration = 0;   // last iteration of the window
  std::array<int, 3> counts{};  // hand, stick, object
};
struct InterestRow {
  std::int64_t iteration = 0;
  std::vector<double> interests;
};
// A choice among several modules producing one space (tool_choices.csv).
struct ChoiceRow {
  std::int64_t iteration = 0;
  int choice = 0;             // index into the producers (0 = the first in file order)
  std::vector<double> point;  // the point it was chosen for
};
struct SpherePositionRow {
  bool bootstrap = false;
  std::int64_t iteration = 0;
  double x = 0, y = 0;
  int box = 0;
};

// Everything a run reports (docs/run-outputs.md).
struct TrialTables {
  // Whether the study's five grids (hand, stick1, stick2, object, boxes) are
  // measured: in the classic scene. Another scene's element spaces are
  // goal_spaces, measured by the default grid rule.
  bool study_spaces = true;
  std::vector<ExplorationRow> exploration;
  std::array<int, ExplorationMeasure::kSpaces> totals{};
  // The goal spaces measured beyond the five, and their grids' cells.
  std::vector<std::string> goal_spaces;
  std::vector<std::int64_t> goal_totals;
  std::vector<BehaviourRow> behaviours;
  std::vector<InterestRow> interests;
  std::vector<std::int8_t> babbling;  // per main iteration; -1 none
  std::vector<ChoiceRow> choices;
  // What tool_choices.csv calls each producer: its input space (stick1, stick2).
  std::vector<std::string> choice_names;
  std::vector<SpherePositionRow> sphere_positions;
};

// The keys of config.json that, with the architecture's modules and the
// condition file's own rule, measure and window, make a condition what it
// is: condition_fingerprint() hashes them, whatever the condition's name,
// file or description.
inline constexpr const char* kConditionKeys[] = {
    "goals",          "module_choice",        "module_epsilon",
    "tool_choice",    "choice_epsilon",       "exploration_noise",
    "bootstrap_iterations", "deviation_neighbours", "local_interest_neighbours",
    "sagg_riac"};
// "fnv1a64:<hex>" of those values of a run's configuration.
std::string condition_fingerprint(const nlohmann::json& config);

class Trial {
 public:
  static constexpr int kInterestEvery = 100;

  explicit Trial(const TrialConfig& config);
  ~Trial();

  // Competence on test goals at the plan's checkpoints (docs/competence.md),
  // set before the first step or replay: the same rows whether the models
  // grow by steps or by a replayed log. Throws core::InputError on a plan
  // that does not fit this trial. It draws nothing and changes no model.
  void evaluate(const EvaluationPlan& plan);
  const CompetenceEvaluation* evaluation() const { return evaluation_.get(); }

  // The configuration with every default resolved (profile's rule, ...).
  const TrialConfig& config() const { return config_; }
  nlohmann::json resolved_json() const;
  const Condition& condition() const { return condition_; }
  const LearningParams& params() const { return params_; }

  std::int64_t completed() const { return completed_; }  // bootstrap included
  // The iterations of random motor babbling before the condition (100, or
  // the condition file's bootstrap_iterations).
  std::int64_t bootstrap() const { return params_.bootstrap_iterations; }
  std::int64_t total() const { return bootstrap() + config_.iterations; }
  bool finished() const { return completed_ >= total(); }

  // One iteration (docs/model.md §4.7); last() is its record.
  void step();
  const IterationRecord& last() const { return record_; }
  // step() in two halves, for a caller that executes the command itself
  // (an agent driven from Python): produce() decides the next command;
  // perceive() learns from what executing `motor` gave and takes the
  // measures. `final` is the classic scene's final state (its measures read
  // it; other scenes' do not). perceive() without a produce() before it is
  // a logic error (std::logic_error). step() is produce(), execute,
  // perceive(): the same draws and the same records.
  const Production& produce();
  void perceive(std::span<const double> motor, std::span<const double> sensory,
                const sim::FinalState& final);
  bool produced() const { return produced_; }
  // Where the scene's random stream of the environment that executes the
  // trial is, for a caller that executes elsewhere (an agent driven from
  // Python): the snapshots then hold that stream, not this environment's
  // own, which nothing moves.
  void set_scene_random_state(const std::string& state) { env_.set_random_state(state); }

  // Resuming: apply a logged iteration (the next one) without executing it.
  void replay(const IterationRecord& r);
  // The state that the log cannot rebuild: random state, interests, tables
  // of interests. load_state() after replaying the log up to its point.
  void save_state(std::ostream& out) const;
  void load_state(std::istream& in);

  const TrialTables& tables() const { return tables_; }
  const Agent& agent() const { return *agent_; }
  const sim::Environment& environment() const { return env_; }
  std::vector<std::string> module_names() const { return agent_->module_names(); }
  // The columns samples.npy gives a choice point: 2 (the study's S_Object),
  // or the dimensions of a condition file's shared space if more.
  int choice_dims() const { return choice_dims_; }

 private:
  void measure(const IterationRecord& r, bool replaying);
  // The rows of a measurement iteration: exploration, and the interests of
  // a hierarchy (not while replaying: the snapshot holds them).
  void measure_rows(std::int64_t main_iteration, bool replaying);
  void push_exploration_row(std::int64_t main_iteration);
  void push_interest_row(std::int64_t main_iteration, bool replaying);

  TrialConfig config_;
  RuleOptions given_rules_;  // the run's options as given, before the defaults
  Condition condition_;
  sim::Environment env_;
  LearningParams params_;
  std::vector<double> rest_sensory_;
  std::unique_ptr<Agent> agent_;
  Random random_;
  std::optional<ExplorationMeasure> exploration_;  // the classic scene's five grids
  std::vector<GoalSpaceGrid> goal_grids_;
  BehaviourMeasure behaviour_;
  TrialTables tables_;
  std::int64_t completed_ = 0;
  bool produced_ = false;  // produce() was called and perceive() has not followed
  IterationRecord record_;
  sim::Outcome outcome_;
  std::vector<double> scratch_;
  int choice_dims_ = 2;
  std::unique_ptr<CompetenceEvaluation> evaluation_;
};

}  // namespace tooluse::learning
