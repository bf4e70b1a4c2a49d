#include "learning/evaluation/competence_evaluation.h"

#include <algorithm>
#include <charconv>
#include <ostream>

#include "core/error.h"
#include "core/number_text.h"

namespace tooluse::learning {

struct CompetenceEvaluation::Set {
  std::shared_ptr<const TestGoalSet> goals;
  SpaceDef space;
  std::unique_ptr<ExploitAnswer> exploit;
  // A learner that keeps no model (motor babbling reads none): the model it
  // would have is every iteration's outcome, as its module learns them all.
  std::unique_ptr<DatasetAnswer> exploit_data;
  std::unique_ptr<DatasetAnswer> dataset;
  bool answers(AnswerRule rule) const {
    return rule == AnswerRule::exploit ? exploit || exploit_data : bool(dataset);
  }
};

std::vector<std::int64_t> parse_checkpoints(std::string_view text, std::string_view option) {
  std::vector<std::int64_t> out;
  const std::string name(option);
  if (text.empty()) throw core::InputError(name + ": give a list of iterations such as 0,25000,50000");
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part =
        text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    std::int64_t v = -1;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || r.ec != std::errc() || r.ptr != part.data() + part.size() || v < 0) {
      throw core::InputError(name + ": '" + std::string(part) +
                             "' is not a number of iterations (a list such as 0,25000,50000)");
    }
    if (!out.empty() && v <= out.back()) {
      throw core::InputError(name + ": the iterations must be ascending and distinct (" +
                             std::to_string(v) + " after " + std::to_string(out.back()) + ")");
    }
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<std::shared_ptr<const TestGoalSet>> load_goal_sets(std::string_view list) {
  std::vector<std::shared_ptr<const TestGoalSet>> sets;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string part(
        list.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (part.empty()) throw core::InputError("--goals: an empty name in '" + std::string(list) + "'");
    auto set = load_test_goal_set(part);
    for (const auto& s : sets) {
      if (s->name == set->name) {
        throw core::InputError("--goals: two sets are named '" + set->name + "' (" + s->file +
                               ", " + set->file + "): competence.csv tells sets by name");
      }
    }
    sets.push_back(std::move(set));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return sets;
}

std::vector<AnswerRule> parse_answer_rules(std::string_view list) {
  std::vector<AnswerRule> rules;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string part(
        list.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    AnswerRule r;
    try {
      r = parse_answer_rule(part);
    } catch (const core::InputError& e) {
      throw core::InputError("--answer: " + std::string(e.what()));
    }
    if (std::find(rules.begin(), rules.end(), r) != rules.end()) {
      throw core::InputError("--answer: '" + part + "' is given twice");
    }
    rules.push_back(r);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return rules;
}


CompetenceEvaluation::CompetenceEvaluation(const EvaluationPlan& plan, const Condition& condition,
                                           const sim::Environment& environment,
                                           const Agent& agent, std::int64_t iterations)
    : plan_(plan),
      view_(module_view(agent)),
      environment_(environment.shared_profile(), environment.engine(), environment.contact()) {
  if (plan_.at.empty()) throw core::InputError(plan_.option + ": no checkpoint given");
  if (plan_.at.back() > iterations) {
    throw core::InputError(plan_.option + ": " + std::to_string(plan_.at.back()) +
                           " is beyond the run's " + std::to_string(iterations) + " iterations");
  }
  for (const Module* m : view_.modules) module_names_.push_back(m->name);
  for (const Module* m : view_.modules) tool_names_.push_back(m->input().name);
  const bool defaults = plan_.sets.empty();
  const bool no_model =
      condition.kind == AgentKind::flat && condition.flat_goals == FlatGoals::none;
  std::vector<std::shared_ptr<const TestGoalSet>> sets =
      defaults ? default_test_goal_sets() : plan_.sets;
  if (sets.empty()) throw core::InputError("no goal set to evaluate (assets/test-goals is empty)");
  const sim::SensoryLayout& layout = environment.layout();
  for (const auto& goals : sets) {
    auto s = std::make_unique<Set>();
    s->goals = goals;
    s->space = resolve_goal_space(*goals, *condition.graph, layout, environment.motor_dims());
    for (const AnswerRule rule : plan_.rules) {
      if (rule == AnswerRule::dataset) {
        s->dataset = std::make_unique<DatasetAnswer>(s->space, environment.motor_dims());
      } else if (modules_answering(view_, s->space).empty()) {
        const std::string why =
            "no module of the architecture '" + condition.graph->name + "' (condition " +
            condition.name + ") has the space '" + s->space.name +
            "' in its output, so its learner cannot be asked the goals of the set '" +
            goals->name + "'; --answer dataset asks the trial's data instead";
        if (!defaults) throw core::InputError(goals->file + ": " + why);
        not_evaluated_.push_back(why);
      } else if (no_model) {
        s->exploit_data = std::make_unique<DatasetAnswer>(s->space, environment.motor_dims());
      } else {
        s->exploit = std::make_unique<ExploitAnswer>(view_, s->space, environment.motor_dims());
      }
    }
    if (!s->answers(AnswerRule::exploit) && !s->answers(AnswerRule::dataset)) continue;
    sets_.push_back(std::move(s));
  }
  if (sets_.empty()) {
    throw core::InputError("no shipped goal set can be asked of condition " + condition.name +
                           ": " + not_evaluated_.front());
  }
  plan_.sets.clear();
  for (const auto& s : sets_) plan_.sets.push_back(s->goals);
}

CompetenceEvaluation::~CompetenceEvaluation() = default;

void CompetenceEvaluation::observe(std::span<const double> motor,
                                   std::span<const double> sensory) {
  for (auto& s : sets_) {
    if (s->dataset) s->dataset->observe(motor, sensory);
    if (s->exploit_data) s->exploit_data->observe(motor, sensory);
  }
}

void CompetenceEvaluation::reached(std::int64_t main_iteration) {
  if (next_ >= plan_.at.size() || plan_.at[next_] != main_iteration) return;
  ++next_;
  GoalAnswer answer;
  for (std::size_t k = 0; k < sets_.size(); ++k) {
    Set& s = *sets_[k];
    const auto& points = s.goals->points;
    for (const AnswerRule rule : plan_.rules) {
      const bool exploit = rule == AnswerRule::exploit;
      if (!s.answers(rule)) continue;
      for (std::size_t g = 0; g < points.size(); ++g) {
        if (exploit && s.exploit) {
          s.exploit->answer(points[g], answer);
        } else if (exploit) {
          s.exploit_data->answer(points[g], answer);  // module 0: the flat module
        } else {
          s.dataset->answer(points[g], answer);
        }
        environment_.execute(answer.motor, false, outcome_);
        const double error =
            distance(points[g], s.space.values(answer.motor, outcome_.sensory, scratch_));
        rows_.push_back({main_iteration, static_cast<std::uint32_t>(k),
                         static_cast<std::uint32_t>(g), rule, error,
                         static_cast<std::int16_t>(answer.module),
                         static_cast<std::int16_t>(answer.tool)});
      }
    }
  }
}

void CompetenceEvaluation::write_csv(std::ostream& out) const {
  out << "iteration,set,space,goal,answer,error,module,tool\n";
  for (const CompetenceRow& r : rows_) {
    const Set& s = *sets_[r.set];
    const bool exploit = r.rule == AnswerRule::exploit;
    const std::string module =
        r.module < 0 ? "none" : exploit ? module_names_.at(r.module) : "dataset";
    out << r.iteration << ',' << s.goals->name << ',' << s.space.name << ',' << r.goal << ','
        << to_string(r.rule) << ',' << core::format_number(r.error) << ',' << module << ','
        << (r.tool >= 0 ? tool_names_.at(r.tool) : std::string()) << '\n';
  }
}

nlohmann::json CompetenceEvaluation::describe() const {
  nlohmann::json sets = nlohmann::json::array();
  for (const auto& s : sets_) {
    nlohmann::json columns = nlohmann::json::array();
    const auto& names = environment_.layout().column_names();
    for (int c : s->space.columns()) columns.push_back(names.at(c));
    nlohmann::json answers = nlohmann::json::array();
    for (const AnswerRule rule : plan_.rules) {
      if (s->answers(rule)) {
        answers.push_back(std::string(to_string(rule)));
      }
    }
    sets.push_back({{"name", s->goals->name},
                    {"answers", answers},
                    {"description", s->goals->description},
                    {"space", s->space.name},
                    {"columns", columns},
                    {"drawn", s->goals->how},
                    {"count", s->goals->points.size()},
                    {"fingerprint", s->goals->fingerprint}});
  }
  nlohmann::json rules = nlohmann::json::array();
  for (const AnswerRule rule : plan_.rules) rules.push_back(std::string(to_string(rule)));
  return {{"evaluate_at", plan_.at},
          {"answers", rules},
          {"sets", sets},
          {"not_evaluated", not_evaluated_}};
}

}  // namespace tooluse::learning
