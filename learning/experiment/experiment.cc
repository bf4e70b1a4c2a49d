#include "learning/experiment/experiment.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/folder_lock.h"
#include "core/output_folder.h"
#include "core/host.h"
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

nlohmann::json run_config_json(const Trial& trial, const RunOptions& options) {
  nlohmann::json j = trial.resolved_json();
  j["log_samples"] = options.log_samples;
  return j;
}

bool run_finished(const fs::path& out) {
  return fs::exists(out / "provenance.json") && !fs::exists(Checkpoint::folder(out));
}

RunResult run_experiment(const RunOptions& options) {
  validate(options.trial);
  if (options.checkpoint_every < 0) {
    throw core::InputError("--checkpoint-every must be >= 0 (0: no snapshots)");
  }
  Trial trial(options.trial);
  // Before anything is written: a plan that does not fit is refused here.
  if (options.evaluation) trial.evaluate(*options.evaluation);
  const nlohmann::json config = run_config_json(trial, options);
  const fs::path& out = options.out;
  const fs::path config_path = out / "config.json";
  RunResult result;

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
  // Held to the end of the run: a second process on this folder stops here.
  // A finished folder keeps no lock file, however this call ends (finished
  // now, found finished, or refused).
  core::FolderLock lock(out);
  struct RemoveLockIfFinished {
    core::FolderLock& lock;
    const fs::path& out;
    ~RemoveLockIfFinished() {
      if (run_finished(out)) lock.remove();
    }
  } remove_lock_if_finished{lock, out};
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

  Checkpoint checkpoint(out);
  if (existing && checkpoint.has_snapshot()) {
    checkpoint.resume(trial);
    result.resumed_from = trial.completed();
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
    result.already_complete = true;
    if (options.evaluation && !competence_written(*trial.evaluation(), out / "competence.csv")) {
      RunEvaluationOptions e;
      e.run = out;
      e.plan = *options.evaluation;
      e.profile = options.trial.profile;
      e.condition = options.trial.condition;
      evaluate_run(e);
      result.evaluated_after = true;
    }
    return result;
  } else {
    checkpoint.start();
  }

  const std::string started = core::utc_now_iso();
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double next_report = 0;
  const std::int64_t start_count = trial.completed();
  while (!trial.finished()) {
    trial.step();
    checkpoint.append(trial.last());
    const std::int64_t main_done = trial.completed() - trial.bootstrap();
    if (options.checkpoint_every > 0 && main_done > 0 &&
        main_done % options.checkpoint_every == 0 && !trial.finished()) {
      checkpoint.snapshot(trial);
    }
    if (options.stop_after > 0 && trial.completed() >= options.stop_after) return result;
    if (options.progress && (trial.completed() & 255) == 0 && elapsed() >= next_report) {
      options.progress(trial.completed(), trial.total(), elapsed());
      next_report = elapsed() + 0.2;
    }
  }
  result.seconds = elapsed();
  const std::int64_t stepped = trial.completed() - start_count;
  result.iterations_per_second = result.seconds > 0 ? double(stepped) / result.seconds : 0;
  if (options.progress) options.progress(trial.completed(), trial.total(), result.seconds);

  // The final snapshot first: a kill while the tables are written resumes
  // to rewriting them.
  checkpoint.snapshot(trial);
  write_tables(trial, out);
  if (trial.evaluation()) write_competence(*trial.evaluation(), out / "competence.csv");
  if (options.log_samples) {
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
  prov["started"] = started;
  prov["finished"] = core::utc_now_iso();
  prov["profile_fingerprint"] = profile_fingerprint(trial);
  prov["resumed_from_iteration"] = result.resumed_from;
  prov["iterations_stepped"] = stepped;
  prov["seconds"] = result.seconds;
  prov["iterations_per_second"] = result.iterations_per_second;
  write_json(out / "provenance.json", prov);
  checkpoint.remove();
  return result;
}

void write_sample_log(const fs::path& run_dir, const fs::path& path, int motor_dims,
                      int sensory_dims, int choice_dims) {
  Checkpoint checkpoint(run_dir);
  // Count the records first: the .npy header states the shape.
  const fs::path log_path = Checkpoint::folder(run_dir) / "datasets.log";
  std::ifstream in(log_path, std::ios::binary);
  if (!in) throw core::InputError("cannot read the dataset log '" + log_path.string() + "'");
  std::uint64_t rows = 0;
  std::uint32_t n = 0;
  while (in.read(reinterpret_cast<char*>(&n), sizeof n)) {
    in.seekg(n, std::ios::cur);
    ++rows;
  }
  const int cols = 4 + motor_dims + sensory_dims + sensory_dims + choice_dims;
  std::ostringstream dict;
  dict << "{'descr': '<f8', 'fortran_order': False, 'shape': (" << rows << ", " << cols
       << "), }";
  std::string header = dict.str();
  const std::size_t preamble = 10;  // magic (6), version (2), header length (2)
  while ((preamble + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  core::AtomicFile file(path);
  std::ostream& o = file.stream();
  o.write("\x93NUMPY\x01\x00", 8);
  const std::uint16_t hl = static_cast<std::uint16_t>(header.size());
  o.write(reinterpret_cast<const char*>(&hl), 2);
  o << header;
  in.clear();
  in.seekg(0);
  std::string chunk;
  IterationRecord r;
  std::vector<double> row(cols);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (in.read(reinterpret_cast<char*>(&n), sizeof n)) {
    chunk.resize(n);
    if (!in.read(chunk.data(), n)) throw core::InputError("the dataset log is truncated");
    const char* at = chunk.data();
    decode_record(at, chunk.data() + n, r);
    std::fill(row.begin(), row.end(), nan);
    std::size_t c = 0;
    row[c++] = r.bootstrap ? 0 : 1;
    row[c++] = double(r.iteration);
    row[c++] = r.production.babbling < 0 ? nan : r.production.babbling + 1;
    row[c++] = r.production.choice < 0 ? nan : r.production.choice + 1;
    for (int j = 0; j < motor_dims; ++j) row[c + j] = r.production.motor[j];
    c += motor_dims;
    for (int j = 0; j < sensory_dims; ++j) row[c + j] = r.sensory[j];
    c += sensory_dims;
    for (std::size_t j = 0; j < r.production.goal.size(); ++j) row[c + j] = r.production.goal[j];
    c += sensory_dims;
    if (r.production.choice_point.size() > static_cast<std::size_t>(choice_dims) ||
        r.production.goal.size() > static_cast<std::size_t>(sensory_dims)) {
      throw core::InputError("the dataset log '" + log_path.string() +
                             "' holds a record wider than this run's spaces");
    }
    for (std::size_t j = 0; j < r.production.choice_point.size(); ++j) {
      row[c + j] = r.production.choice_point[j];
    }
    o.write(reinterpret_cast<const char*>(row.data()), cols * sizeof(double));
  }
  file.commit();
}

}  // namespace tooluse::learning
