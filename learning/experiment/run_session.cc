#include "learning/experiment/run_session.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/folder_lock.h"
#include "core/host.h"
#include "core/output_folder.h"
#include "learning/experiment/checkpoint.h"
#include "learning/experiment/run_evaluation.h"
#include "learning/experiment/run_writer.h"
#include "learning/experiment/sample_columns.h"

#ifndef TOOLUSE_VERSION
#define TOOLUSE_VERSION "unknown"
#endif

namespace tooluse::learning {

namespace fs = std::filesystem;

namespace {

// What differs between a run folder's config.json and this run's, key by
// key ("seed: was 1, now 43"), so that a user sees which argument to change
// without comparing two long lines. A key the folder lacks is one added by
// a later tooluse; a folder with only such differences was started by an
// earlier version, which is said. Nested objects by their dotted paths
// ("profile_values.environment.arm.grasp_tolerance: was 0.1, now 0.2");
// `only_added` is cleared by any difference but a key `now` adds.
// A value as a message shows it: numbers in their shortest exact form (1,
// not 1.0: a profile's 1.0 and 1 read alike).
// Long objects and arrays (a profile's values) are elided.
std::string shown(const nlohmann::json& v) {
  if (v.is_number_float()) return format_number(v.get<double>());
  std::string text = v.dump();
  if (text.size() > 80 && v.is_structured()) text = v.is_object() ? "{...}" : "[...]";
  return text;
}

void differences(const nlohmann::json& old, const nlohmann::json& now, const std::string& path,
                 std::vector<std::string>& changed, bool& only_added) {
  for (const auto& [key, value] : now.items()) {
    const std::string at = path + key;
    if (!old.contains(key)) {
      changed.push_back(at + ": absent, now " + shown(value));
    } else if (old[key].is_object() && value.is_object()) {
      differences(old[key], value, at + ".", changed, only_added);
    } else if (old[key] != value) {
      changed.push_back(at + ": was " + shown(old[key]) + ", now " + shown(value));
      only_added = false;
    }
  }
  for (const auto& [key, value] : old.items()) {
    if (!now.contains(key)) {
      changed.push_back(path + key + ": was " + shown(value) + ", now absent");
      only_added = false;
    }
  }
}

// `finished`: the folder holds a finished run (an unfinished one of an
// earlier version can only be finished by that version).
std::string config_differences(const nlohmann::json& old, const nlohmann::json& now,
                               bool finished = false) {
  if (!old.is_object() || !now.is_object()) return "was " + old.dump() + ", now " + now.dump();
  std::vector<std::string> changed;
  bool only_added = true;
  differences(old, now, "", changed, only_added);
  std::string list;
  for (std::size_t k = 0; k < changed.size() && k < 8; ++k) list += (k ? "; " : "") + changed[k];
  if (changed.size() > 8) list += "; and " + std::to_string(changed.size() - 8) + " more";
  if (only_added && finished) {
    list += " (the run was finished by an earlier tooluse, whose configuration had no such "
            "keys, and a condition file's [learning] now sets values it did not have: use a "
            "new folder for this condition)";
  } else if (only_added) {
    list += " (the folder was started by an earlier tooluse, whose configuration had no such "
            "keys: finish it with that version, or start over in a new folder)";
  }
  return list;
}

// Two configurations that differ in the profile's values alone: the same
// arguments, with a profile file edited in between.
bool only_profile_values_differ(nlohmann::json old, nlohmann::json now) {
  if (!old.is_object() || !now.is_object() || !old.contains("profile_values")) return false;
  old.erase("profile_values");
  now.erase("profile_values");
  return old == now;
}

// A finished run an earlier tooluse made of these arguments: every key its
// config.json has equals this run's, and the keys added since hold what that
// version did without them. It had none of a condition file's knobs (so the
// study's values are in force only when the file's [learning] sets none but
// the rule, measure and window, which the old keys record), and no grids
// beyond the five (its exploration.csv lacks their rows: the report reads a
// space only where every trial of a condition measured it). Such a run is
// final: a sweep grown or re-run by this version skips it.
bool finished_by_an_earlier_tooluse(const nlohmann::json& old, const nlohmann::json& now) {
  if (!old.is_object() || !now.is_object()) return false;
  for (const auto& [key, value] : old.items()) {
    if (!now.contains(key) || now[key] != value) return false;
  }
  const auto own = now.find("condition_learning");
  if (own == now.end() || !own->is_object()) return false;
  for (const auto& [key, value] : own->items()) {
    if (key != "rule" && key != "interest" && key != "interest_window") return false;
  }
  return true;
}


// Empty but for the lock file a killed run leaves behind.
bool empty_folder(const fs::path& p) { return core::FolderLock::holds_only_a_lock_file(p); }

// FNV-1a of the profile's canonical values (core/toml_canonical.h), in hex:
// a finished run records it, so that a sweep resumed after the profile was
// edited does not mix trials of two profiles under one name.
std::string profile_fingerprint(const Trial& trial) { return fingerprint(profile_values(trial)); }

}  // namespace

RunSession::RunSession(const RunOptions& options) : options_(options) {
  validate(options.trial);
  if (options.checkpoint_every < 0) {
    throw core::InputError("--checkpoint-every must be >= 0 (0: no snapshots)");
  }
  trial_ = std::make_unique<Trial>(options.trial);
  Trial& trial = *trial_;
  // Before anything is written: a plan that does not fit is refused here.
  if (options.evaluation) trial.evaluate(*options.evaluation);
  const nlohmann::json config = run_config_json(trial, options);
  const fs::path& out = options.out;
  const fs::path config_path = out / "config.json";

  if (fs::exists(out) && !fs::is_directory(out)) {
    throw core::InputError("--out '" + out.string() + "' exists and is not a folder");
  }
  // A run inside another run's folder would be read as part of it, and one
  // in its .checkpoint deleted when it finishes; one in a report folder,
  // deleted by the next report.
  core::refuse_inside_run_or_report(out, "output folder");
  auto not_empty = [&] {
    return core::InputError("output folder '" + out.string() +
                            "' is not empty; pass --resume to continue the run in it, or choose "
                            "a new folder");
  };
  auto no_config = [&] {
    return core::InputError("cannot resume in '" + out.string() + "': it holds no config.json");
  };
  if (fs::exists(out) && !empty_folder(out)) {
    if (!options.resume) throw not_empty();
    // Before the lock file is made: a folder of someone else's files is left as it was.
    if (!fs::exists(config_path)) throw no_config();
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    throw core::InputError("cannot create output folder '" + out.string() + "': " +
                           ec.message());
  }
  // Held while the session is open: a second process on this folder stops
  // here. A finished folder keeps no lock file, however the session ends
  // (finished now, found finished, or refused: the destructor, or the
  // guard below while the constructor may still throw).
  lock_ = std::make_unique<core::FolderLock>(out);
  struct RemoveLockIfFinished {
    core::FolderLock& lock;
    const fs::path& out;
    bool armed = true;
    ~RemoveLockIfFinished() {
      if (armed && run_finished(out)) lock.remove();
    }
  } remove_lock_if_finished{*lock_, out};
  const bool existing = !empty_folder(out);
  if (existing && !options.resume) throw not_empty();
  if (existing) {
    if (!fs::exists(config_path)) throw no_config();
    const nlohmann::json old = read_json(config_path);
    if (old != config && !(run_finished(out) && finished_by_an_earlier_tooluse(old, config))) {
      const sim::Profile& profile = trial.environment().profile();
      if (only_profile_values_differ(old, config)) {
        const std::string list = config_differences(old["profile_values"], config["profile_values"]);
        throw core::InputError(
            run_finished(out)
                ? "the run in '" + out.string() + "' finished with other values of the profile '" +
                      profile.name + "' (" + profile.source + "): " + list +
                      "; it was edited since: restore it, or use a new folder"
                : "cannot resume in '" + out.string() + "': the profile '" + profile.name +
                      "' (" + profile.source + ") differs from the one the run started with: " +
                      list + "; restore it, or start the run over in a new folder");
      }
      throw core::InputError("cannot resume in '" + out.string() +
                             "': its config.json differs from these arguments: " +
                             config_differences(old, config, run_finished(out)));
    }
  } else {
    write_json(config_path, config);
  }

  checkpoint_ = std::make_unique<Checkpoint>(out);
  if (existing && checkpoint_->has_snapshot()) {
    checkpoint_->resume(trial);
    result_.resumed_from = trial.completed();
  } else if (existing && run_finished(out)) {
    // A finished run's files are final, if they were made from this
    // profile's values (runs finished before provenance.json recorded
    // profile_fingerprint have none to compare).
    const nlohmann::json prov = read_json(out / "provenance.json");
    const std::string now = profile_fingerprint(trial);
    if (prov.contains("profile_fingerprint") && prov["profile_fingerprint"] != now) {
      const sim::Profile& profile = trial.environment().profile();
      throw core::InputError("the run in '" + out.string() + "' finished with other values of "
                             "the profile '" + profile.name + "' (" + profile.source +
                             ": fingerprint " + prov["profile_fingerprint"].dump() + ", now \"" +
                             now + "\"); it was edited since: restore it, or use a new folder");
    }
    result_.already_complete = true;
    complete_ = true;
    if (options.evaluation && !competence_written(*trial.evaluation(), out / "competence.csv")) {
      RunEvaluationOptions e;
      e.run = out;
      e.plan = *options.evaluation;
      e.profile = options.trial.profile;
      e.condition = options.trial.condition;
      evaluate_run(e);
      result_.evaluated_after = true;
    }
    return;
  } else {
    checkpoint_->start();
  }
  remove_lock_if_finished.armed = false;  // the destructor's now
  started_ = core::utc_now_iso();
  t0_ = std::chrono::steady_clock::now();
  start_count_ = trial.completed();
  // A snapshot at the very end of a run that was killed while writing its
  // tables resumes to the last iteration: finish it.
  if (trial.finished()) finish();
}

RunSession::~RunSession() {
  // Even when the constructor threw after the lock was taken (the guard
  // there) or a caller dropped the session midway: the lock of a finished
  // folder goes; an unfinished one's stays, as after a kill.
  if (lock_ && run_finished(options_.out)) lock_->remove();
}

void RunSession::step() {
  if (complete_) throw std::logic_error("RunSession::step() on a complete run");
  trial_->step();
  after_step();
}

const Production& RunSession::produce() {
  if (complete_) {
    throw core::InputError("the run in '" + options_.out.string() + "' is complete: its " +
                           std::to_string(trial_->total()) + " iterations are done");
  }
  return trial_->produce();
}

void RunSession::perceive(std::span<const double> motor, std::span<const double> sensory,
                          const sim::FinalState& final) {
  if (complete_) {
    throw core::InputError("the run in '" + options_.out.string() + "' is complete: its " +
                           std::to_string(trial_->total()) + " iterations are done");
  }
  trial_->perceive(motor, sensory, final);
  after_step();
}

void RunSession::after_step() {
  Trial& trial = *trial_;
  checkpoint_->append(trial.last());
  const std::int64_t main_done = trial.completed() - trial.bootstrap();
  if (options_.checkpoint_every > 0 && main_done > 0 &&
      main_done % options_.checkpoint_every == 0 && !trial.finished()) {
    checkpoint_->snapshot(trial);
  }
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  };
  if (options_.progress && (trial.completed() & 255) == 0 && elapsed() >= next_report_) {
    options_.progress(trial.completed(), trial.total(), elapsed());
    next_report_ = elapsed() + 0.2;
  }
  if (trial.finished()) finish();
}

void RunSession::finish() {
  Trial& trial = *trial_;
  const fs::path& out = options_.out;
  result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const std::int64_t stepped = trial.completed() - start_count_;
  result_.iterations_per_second = result_.seconds > 0 ? double(stepped) / result_.seconds : 0;
  if (options_.progress) options_.progress(trial.completed(), trial.total(), result_.seconds);

  // The final snapshot first: a kill while the tables are written resumes
  // to rewriting them.
  checkpoint_->snapshot(trial);
  write_tables(trial, out);
  if (trial.evaluation()) write_competence(*trial.evaluation(), out / "competence.csv");
  if (options_.log_samples) {
    write_sample_log(out, out / "samples.npy", trial.environment().motor_dims(),
                     trial.environment().layout().dims(), trial.choice_dims());
    write_sample_columns(out / kSampleColumnsName,
                         sample_columns(trial.environment().layout(),
                                        trial.environment().motor_dims(), trial.choice_dims()));
  }
  nlohmann::json prov;
  prov["version"] = TOOLUSE_VERSION;
  prov["host"] = core::host_name();
  prov["compiler"] = __VERSION__;
  prov["started"] = started_;
  prov["finished"] = core::utc_now_iso();
  prov["profile_fingerprint"] = profile_fingerprint(trial);
  prov["resumed_from_iteration"] = result_.resumed_from;
  prov["iterations_stepped"] = stepped;
  prov["seconds"] = result_.seconds;
  prov["iterations_per_second"] = result_.iterations_per_second;
  write_json(out / "provenance.json", prov);
  checkpoint_->remove();
  complete_ = true;
  lock_->remove();  // the folder's work is done: it is a finished run from here
}

}  // namespace tooluse::learning
