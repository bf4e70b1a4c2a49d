#pragma once
// One trial's run folder, open while the trial is stepped: what
// run_experiment (`tooluse run`) does before, between and after the steps,
// for any caller that steps the trial, the C++ loop or an agent driven
// from Python (produce(), execute elsewhere, perceive()). The same
// configuration gives the same files whichever drives it.
//
// Opening checks and locks the folder, writes config.json (or checks it
// against the folder's) and resumes from the last snapshot; each perceived
// iteration is appended to the dataset log, with a snapshot every
// checkpoint_every iterations; the last one writes the tables, the sample
// log and provenance.json. A session dropped before its last iteration
// leaves the folder as a kill would: resumable.
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "learning/experiment/experiment.h"

namespace tooluse::core {
class FolderLock;
}

namespace tooluse::learning {

class Checkpoint;

class RunSession {
 public:
  // Throws core::InputError as run_experiment does (a folder of another
  // run, a damaged checkpoint, ...), before anything is written where it
  // can be.
  explicit RunSession(const RunOptions& options);
  ~RunSession();
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  // The folder holds the finished run: found so when opened, or finished
  // by the last perceive().
  bool complete() const { return complete_; }
  const RunResult& result() const { return result_; }
  Trial& trial() { return *trial_; }
  const Trial& trial() const { return *trial_; }
  const RunOptions& options() const { return options_; }

  // One iteration by the trial's own environment (the C++ loop).
  void step();
  // The two halves, for a caller that executes the command itself
  // (Trial::produce(), Trial::perceive()). Both refuse a complete run.
  const Production& produce();
  void perceive(std::span<const double> motor, std::span<const double> sensory,
                const sim::FinalState& final);

 private:
  void after_step();
  void finish();

  RunOptions options_;
  std::unique_ptr<Trial> trial_;
  std::unique_ptr<core::FolderLock> lock_;
  std::unique_ptr<Checkpoint> checkpoint_;
  RunResult result_;
  bool complete_ = false;
  std::string started_;
  std::chrono::steady_clock::time_point t0_;
  double next_report_ = 0;
  std::int64_t start_count_ = 0;
};

}  // namespace tooluse::learning
