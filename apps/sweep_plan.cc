#include "apps/sweep_plan.h"

#include <cstdio>
#include <fstream>
#include <limits>

#include "apps/rule_options.h"
#include "apps/shell_words.h"
#include "core/error.h"
#include "core/folder_lock.h"
#include "core/host.h"
#include "core/output_folder.h"
#include "learning/agents/condition.h"
#include "learning/experiment/trial.h"

namespace tooluse::apps {

namespace fs = std::filesystem;

std::vector<PlannedTrial> plan_sweep(SweepSettings& s, SweepGrowth growth) {
  s.conditions.clear();
  // "H1,H1-CL" -> each name resolved; "paper" / "all" expand; a path to a
  // condition file is kept as given, its folder named after the file.
  std::vector<std::string> names;
  std::string text = s.conditions_text;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    std::string name = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                    : comma - start);
    if (name.empty()) throw core::InputError("--conditions: empty name in '" + text + "'");
    for (const std::string& c : learning::condition_names(name)) {
      const std::string folder = learning::condition(c).name;
      for (const std::string& seen : names) {
        if (seen == folder) {
          throw core::InputError("--conditions: '" + folder + "' is listed twice" +
                                 (folder == c ? "" : " (as " + c + ")"));
        }
      }
      names.push_back(folder);
      s.conditions.push_back(c);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (s.trials < 1) throw core::InputError("--trials must be >= 1, got " + std::to_string(s.trials));
  if (s.iterations < 1) {
    throw core::InputError("--iterations must be >= 1, got " + std::to_string(s.iterations));
  }
  if (s.out.empty()) throw core::InputError("--out: a folder is needed");
  if (s.seed_base > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(s.trials - 1)) {
    throw core::InputError("--seed-base " + std::to_string(s.seed_base) + ": the seeds of " +
                           std::to_string(s.trials) + " trials would pass 2^64 - 1");
  }

  // A trial of each condition is built (profile, engine, contact, interest,
  // rule resolved) before anything is written: a typo is refused here, not
  // by every trial later, and never recorded in a manifest.
  std::vector<std::int64_t> totals;
  for (const std::string& c : s.conditions) {
    learning::RunOptions r = run_options(s, {c, 0, s.seed_base, s.out});
    learning::Trial check(r.trial);
    if (r.evaluation) check.evaluate(*r.evaluation);
    totals.push_back(check.total());
  }

  std::error_code ec;
  if (fs::exists(s.out, ec) && !fs::is_directory(s.out, ec)) {
    throw core::InputError("--out '" + s.out.string() + "' exists and is not a folder");
  }
  core::refuse_inside_run_or_report(s.out, "--out");
  if (core::is_run_folder(s.out)) {
    throw core::InputError("--out '" + s.out.string() + "' is a run folder (it holds " +
                           core::kRunConfigName + "), not a sweep folder; choose a new folder");
  }
  const fs::path manifest = s.out / kManifestName;
  if (fs::exists(manifest)) {
    nlohmann::json old;
    try {
      std::ifstream in(manifest);
      old = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw core::InputError("'" + manifest.string() + "' is not a readable sweep manifest: " +
                             e.what());
    }
    if (!old.is_object()) {
      throw core::InputError("'" + manifest.string() + "' is not a sweep manifest (expected a " +
                             "JSON object, found " + old.type_name() + ")");
    }
    const nlohmann::json now = sweep_settings_json(s);
    const auto command = old.find("command");
    const std::string old_command =
        command != old.end() && command->is_string() ? command->get<std::string>() : "?";
    for (const auto& [key, value] : now.items()) {
      // More trials of the same settings grow the sweep: trials 0..k-1 are
      // the same runs (seed_base + k), so the folders there stay as they
      // are and the new ones are added. Fewer would drop finished trials
      // from the manifest (and renumber a cluster sweep's tasks).
      const auto was = old.find(key);
      if (key == "trials" && was != old.end() && was->is_number_integer()) {
        const auto recorded = was->get<std::int64_t>();
        if (recorded > s.trials) {
          throw core::InputError("'" + s.out.string() + "' holds a sweep of " +
                                 std::to_string(recorded) + " trials per condition; --trials " +
                                 std::to_string(s.trials) +
                                 " would leave trials out of it (a sweep can grow, not shrink); "
                                 "its command was: " +
                                 old_command + "\nuse that command to resume it, or another --out");
        }
        if (recorded < s.trials && growth == SweepGrowth::allowed) continue;
      }
      if (!old.contains(key) || old[key] != value) {
        throw core::InputError("'" + s.out.string() + "' holds a sweep made with other settings (" +
                               key + " was " + (old.contains(key) ? old[key].dump() : "absent") +
                               ", now " + value.dump() + "); its command was: " + old_command +
                               "\nuse another --out, or that command to resume it");
      }
    }
  } else if (fs::exists(s.out) && !core::FolderLock::holds_only_a_lock_file(s.out)) {
    throw core::InputError("'" + s.out.string() +
                           "' is not empty and holds no sweep manifest (sweep.json); choose a new "
                           "folder");
  }

  std::vector<PlannedTrial> plan;
  for (std::size_t i = 0; i < s.conditions.size(); ++i) {
    for (int k = 0; k < s.trials; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "trial-%02d", k);
      plan.push_back({s.conditions[i], k, s.seed_base + static_cast<std::uint64_t>(k),
                      s.out / names[i] / name, totals[i]});
    }
  }
  return plan;
}

void check_trial_folder(const PlannedTrial& t) {
  std::error_code ec;
  const fs::path& f = t.folder;
  if (fs::exists(f.parent_path(), ec) && !fs::is_directory(f.parent_path(), ec)) {
    throw core::InputError("'" + f.parent_path().string() + "' exists and is not a folder; the " +
                           "trials of " + t.condition + " go into it");
  }
  core::refuse_inside_run_or_report(f, "the trial folder");
  if (!fs::exists(f, ec)) return;
  if (!fs::is_directory(f, ec)) {
    throw core::InputError("the trial folder '" + f.string() + "' exists and is not a folder");
  }
  if (!fs::exists(f / core::kRunConfigName, ec) && !core::FolderLock::holds_only_a_lock_file(f)) {
    throw core::InputError("the trial folder '" + f.string() + "' holds files but no " +
                           core::kRunConfigName + ": they are not a tooluse run, and the " +
                           "sweep does not write among them; move them out, or use another --out");
  }
}

nlohmann::json sweep_settings_json(const SweepSettings& s) {
  return {{"conditions", s.conditions},
          {"trials", s.trials},
          {"iterations", s.iterations},
          {"seed_base", s.seed_base},
          {"profile", s.profile},
          {"engine", s.engine},
          {"contact", s.contact},
          {"interest", s.rules.interest},
          {"learning_rule", s.rules.learning_rule},
          {"neighbour_ties", s.rules.neighbour_ties},
          {"choice_ties", s.rules.choice_ties},
          {"motor_clip", s.rules.motor_clip},
          {"competence_floor", s.rules.competence_floor ? nlohmann::json(*s.rules.competence_floor)
                                                        : nlohmann::json()},
          {"measure_every", s.measure_every},
          {"checkpoint_every", s.checkpoint_every}};
}

nlohmann::json manifest_head(const SweepSettings& s, const std::string& command) {
  nlohmann::json m = sweep_settings_json(s);
  m["command"] = command;
  m["version"] = TOOLUSE_VERSION;
  m["host"] = core::host_name();
  return m;
}

std::vector<std::string> sweep_arguments(const SweepSettings& s) {
  std::string conditions;
  for (const auto& c : s.conditions) conditions += (conditions.empty() ? "" : ",") + c;
  std::vector<std::string> args = {"--conditions", conditions,
                                   "--trials",     std::to_string(s.trials),
                                   "--iterations", std::to_string(s.iterations),
                                   "--out",        s.out.string(),
                                   "--seed-base",  std::to_string(s.seed_base),
                                   "--profile",    s.profile,
                                   "--engine",     s.engine};
  if (!s.contact.empty()) args.insert(args.end(), {"--contact", s.contact});
  for (const std::string& a : rule_arguments(s.rules)) args.push_back(a);
  args.insert(args.end(), {"--measure-every", std::to_string(s.measure_every),
                           "--checkpoint-every", std::to_string(s.checkpoint_every)});
  for (const std::string& a : evaluation_arguments(s.evaluation, "--evaluate-at")) args.push_back(a);
  return args;
}

std::string sweep_command_line(const SweepSettings& s) {
  return "tooluse sweep " + shell_join(sweep_arguments(s));
}

learning::RunOptions run_options(const SweepSettings& s, const PlannedTrial& t) {
  learning::RunOptions r;
  r.trial.profile = s.profile;
  r.trial.condition = t.condition;
  r.trial.engine = s.engine;
  r.trial.contact = s.contact;
  r.trial.rules = s.rules;
  r.trial.iterations = s.iterations;
  r.trial.seed = t.seed;
  r.trial.measure_every = s.measure_every;
  r.out = t.folder;
  r.checkpoint_every = s.checkpoint_every;
  r.resume = true;  // a fresh folder starts, a killed one resumes, a finished one is skipped
  r.evaluation = evaluation_plan(s.evaluation, "--evaluate-at");
  return r;
}

}  // namespace tooluse::apps
