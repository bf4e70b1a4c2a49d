#pragma once
// How long and how much memory one trial of a sweep needs, measured rather
// than guessed: the cluster scripts ask for this (with a margin), so that a
// task is neither killed at its time limit nor queued behind an oversized
// request.
#include <cstdint>
#include <string>
#include <vector>

#include "learning/experiment/trial.h"

namespace tooluse::apps {

struct TrialSizing {
  std::string condition;
  std::int64_t measured_iterations = 0;  // stepped in the measurement (bootstrap included)
  double measured_seconds = 0;
  double measured_bytes = 0;             // heap in use at the end of the measurement
  // Extrapolated to the whole trial (bootstrap + N iterations).
  double estimated_seconds = 0;
  double estimated_bytes = 0;
};

// Steps a trial with `config` (its N and seed) for at most `max_iterations`
// (bootstrap included) or `budget_seconds`, whichever comes first, and
// extrapolates. The cost of an iteration grows with the data (k-NN search,
// SAGG-RIAC regions), so the time is extrapolated with a per-iteration cost
// that grows linearly, fitted on the two halves of the measurement: exact
// for SAGG-RIAC's linear growth, an overestimate for the k-NN's logarithmic
// one. Memory (the datasets) grows linearly with the iterations.
TrialSizing size_trial(const learning::TrialConfig& config, std::int64_t max_iterations,
                       double budget_seconds);

// What a cluster task asks for, from the sizings of every condition.
struct TaskResources {
  std::int64_t minutes = 0;    // --time
  std::int64_t megabytes = 0;  // --mem
};

// The largest time and memory over the conditions, with a margin: time x 2
// plus 5 minutes (a shared node can be twice as slow as this one), memory
// x 1.5 plus 128 MB (the program itself and vectors growing by doubling),
// in whole minutes and multiples of 64 MB.
TaskResources task_resources(const std::vector<TrialSizing>& sizings);

// "D-HH:MM:SS" for Slurm's --time.
std::string slurm_time(std::int64_t minutes);

}  // namespace tooluse::apps
