#include "learning/experiment/run_evaluation.h"

#include <stdlib.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_folder.h"
#include "learning/experiment/experiment.h"
#include "learning/experiment/run_writer.h"
#include "sim/profile.h"

namespace tooluse::learning {

namespace fs = std::filesystem;

namespace {

constexpr const char* kHeader = "iteration,set,space,goal,answer,error,module,tool";
// The tables a rebuilt trial must give again, byte for byte.
constexpr const char* kTables[] = {"exploration.csv",   "behaviours.csv", "interests.csv",
                                   "babbling.csv",      "tool_choices.csv",
                                   "sphere_positions.csv"};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}


// A file tooluse wrote as competence output (so that it may be replaced).
bool ours_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string first;
  std::getline(in, first);
  return first == kHeader;
}
bool ours_json(const fs::path& p) {
  try {
    const nlohmann::json j = read_json(p);
    return j.is_object() && j.contains("evaluate_at") && j.contains("sets");
  } catch (const core::InputError&) {
    return false;
  }
}

// Where an existing file may be replaced: refused with the reason.
void check_writable(const fs::path& p, bool (*ours)(const fs::path&), const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_regular_file(st) || !ours(p)) {
    throw core::InputError("'" + p.string() + "' exists and is not " + what +
                           " tooluse wrote: it is left as it is; choose another --out");
  }
}

// A private folder for the rebuilt tables, removed however this ends.
struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    std::string t = (fs::temp_directory_path() / "tooluse-evaluate-XXXXXX").string();
    if (::mkdtemp(t.data()) == nullptr) {
      throw core::InputError("cannot make a temporary folder in " +
                             fs::temp_directory_path().string());
    }
    path = t;
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

fs::path competence_json_path(const fs::path& csv) {
  fs::path j = csv;
  j.replace_extension(".json");
  return j;
}

void write_competence(const CompetenceEvaluation& evaluation, const fs::path& csv) {
  {
    core::AtomicFile file(csv);
    evaluation.write_csv(file.stream());
    file.commit();
  }
  // Last: competence_written() trusts the description only with its rows.
  write_json(competence_json_path(csv), evaluation.describe());
}

bool competence_written(const CompetenceEvaluation& evaluation, const fs::path& csv) {
  const fs::path json = competence_json_path(csv);
  if (!fs::is_regular_file(csv) || !fs::is_regular_file(json) || !ours_csv(csv)) return false;
  try {
    return read_json(json) == evaluation.describe();
  } catch (const core::InputError&) {
    return false;
  }
}

TrialConfig trial_config_of(const nlohmann::json& config, const fs::path& file,
                            const std::string& profile, const std::string& condition) {
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!config.is_object() || !config.contains(key)) {
      throw core::InputError("'" + file.string() + "': no '" + key +
                             "': not the configuration of a tooluse run");
    }
    return config[key];
  };
  auto text = [&](const nlohmann::json& v, const char* key) {
    if (!v.is_string()) throw core::InputError("'" + file.string() + "': " + key + " is not a string");
    return v.get<std::string>();
  };
  TrialConfig t;
  try {
    t.profile = profile.empty() ? text(need("profile"), "profile") : profile;
    t.condition = !condition.empty()             ? condition
                  : config.contains("condition_file") ? text(config["condition_file"], "condition_file")
                                                      : text(need("condition"), "condition");
    t.engine = text(need("engine"), "engine");
    t.contact = need("contact").is_null() ? "" : text(config["contact"], "contact");
    // The options as the run was given them; a run from before they were
    // recorded ran with the values in force, which give the same rules.
    const nlohmann::json& rules =
        config.contains("rule_options") ? config["rule_options"] : config;
    auto rule = [&](const char* key) {
      return rules.contains(key) && rules[key].is_string() ? rules[key].get<std::string>() : "";
    };
    t.rules.learning_rule = rule("learning_rule");
    t.rules.interest = rule("interest");
    t.rules.neighbour_ties = rule("neighbour_ties");
    t.rules.choice_ties = rule("choice_ties");
    t.rules.motor_clip = rule("motor_clip");
    if (rules.contains("competence_floor") && rules["competence_floor"].is_number()) {
      t.rules.competence_floor = rules["competence_floor"].get<double>();
    }
    t.iterations = need("iterations").get<std::int64_t>();
    t.seed = need("seed").get<std::uint64_t>();
    t.measure_every = need("measure_every").get<std::int64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError("'" + file.string() + "': " + e.what());
  }
  return t;
}

RunEvaluationResult evaluate_run(const RunEvaluationOptions& options) {
  const fs::path& run = options.run;
  const fs::path out = options.out.empty() ? run / "competence.csv" : options.out;
  const fs::path config_path = run / "config.json";
  if (!fs::is_directory(run)) throw core::InputError("'" + run.string() + "' is not a folder");
  if (!fs::exists(config_path)) {
    throw core::InputError("'" + run.string() + "' holds no config.json: not a run folder");
  }
  if (!run_finished(run)) {
    throw core::InputError("the run in '" + run.string() +
                           "' is unfinished (no provenance.json, or its .checkpoint is still "
                           "there): finish it with tooluse run --resume, then evaluate it");
  }
  const nlohmann::json config = read_json(config_path);
  const TrialConfig trial_config =
      trial_config_of(config, config_path, options.profile, options.condition);
  // A user's profile is recorded by name, a condition file by the path it
  // was given as: say which option finds them.
  if (options.profile.empty()) {
    try {
      sim::load_profile(trial_config.profile);
    } catch (const core::InputError& e) {
      throw core::InputError("the run in '" + run.string() + "' used the profile '" +
                             trial_config.profile + "', which is not a shipped one (" + e.what() +
                             "): give its file with --profile");
    }
  }
  if (options.condition.empty() && config.contains("condition_file") &&
      !fs::exists(trial_config.condition)) {
    throw core::InputError("the run in '" + run.string() + "' used the condition file '" +
                           trial_config.condition +
                           "', which is not there (from this folder): give it with --condition");
  }
  Trial trial(trial_config);
  nlohmann::json rebuilt = trial.resolved_json();
  rebuilt["log_samples"] = config.value("log_samples", false);
  // Every key the run recorded must be what this trial is (a run of an
  // earlier tooluse has fewer keys: its tables decide below).
  for (const auto& [key, value] : config.items()) {
    if (!rebuilt.contains(key) || rebuilt[key] != value) {
      const std::string now = rebuilt.contains(key) ? rebuilt[key].dump() : "absent";
      throw core::InputError(
          "cannot rebuild the run in '" + run.string() + "': its config.json's " + key + " is " +
          (value.dump().size() > 80 ? std::string("{...}") : value.dump()) + ", this tooluse makes " +
          (now.size() > 80 ? std::string("{...}") : now) +
          (key == "profile_values" ? " (the profile was edited since: restore it, or give "
                                     "its file with --profile)"
                                   : ""));
    }
  }
  // Where it goes: a file of a run or report folder other than this run's
  // would be read as part of it.
  if (fs::absolute(out).parent_path().lexically_normal() !=
      fs::absolute(run).lexically_normal()) {
    core::refuse_inside_run_or_report(fs::absolute(out).parent_path(), "--out");
  }
  check_writable(out, ours_csv, "a competence table");
  check_writable(competence_json_path(out), ours_json, "a competence description");
  trial.evaluate(options.plan);
  RunEvaluationResult result;
  result.not_evaluated = trial.evaluation()->not_evaluated();
  if (competence_written(*trial.evaluation(), out)) {
    result.already_written = true;
    return result;
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (!trial.finished()) {
    trial.step();
    if (options.progress && (trial.completed() & 4095) == 0) {
      options.progress(trial.completed(), trial.total());
    }
  }
  result.iterations = trial.completed();
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The proof that the models evaluated were the run's: its tables again.
  {
    ScratchFolder scratch;
    write_tables(trial, scratch.path);
    for (const char* name : kTables) {
      if (!fs::exists(run / name)) {
        throw core::InputError("cannot rebuild the run in '" + run.string() + "': it has no " +
                               name);
      }
      if (read_text(run / name) != read_text(scratch.path / name)) {
        throw core::InputError(
            "cannot rebuild the run in '" + run.string() + "': its " + name +
            " differs from what this tooluse computes from its config.json (it was made by "
            "another version, or edited); nothing was written");
      }
    }
  }
  write_competence(*trial.evaluation(), out);
  return result;
}

}  // namespace tooluse::learning
