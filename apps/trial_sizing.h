#pragma once
// How long and how much memory one trial of a sweep needs, measured rather
// than guessed: the cluster scripts ask for this (with a margin), so that a
// task is neither killed at its time limit nor queued behind an oversized
// request.
#include <cstdint>
#include <string>
#include <utility>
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

// How far a sizing steps a trial, at most: the cost of an H0-GB iteration
// only starts to grow after some 25 000 iterations (its 25-D trees prune
// less as the points spread out), so a measurement of 20 000 saw none of
// the growth and sized a 300 000-iteration trial at 2 s for 7 s, one of
// 3 000 000 at 55 s for 203 s (docs/slurm.md). 60 000 iterations of each
// of the paper's six conditions take about 4 s on the project's VM.
constexpr std::int64_t kSizingIterations = 60000;

// Steps a trial with `config` (its N and seed) for at most `max_iterations`
// (bootstrap included) or `budget_seconds`, whichever comes first, and
// extrapolates (extrapolate_seconds()). Memory (the datasets) grows
// linearly with the iterations.
TrialSizing size_trial(const learning::TrialConfig& config, std::int64_t max_iterations,
                       double budget_seconds);

// The seconds of `total` iterations, from the times of the first n:
// `marks` are (iterations done, seconds since the start), increasing, from
// (0, 0) to (n, T(n)). The cost of an iteration grows with the data (k-NN
// search, SAGG-RIAC regions), so it is modelled as c(k) = a + b k: b is
// the median of the slopes between the mean costs of every two sixteenths
// of the measurement (Theil-Sen: the moments when a search index
// reorganises itself, up to some 0.3 s at once, neither hide the growth nor
// fake it), a such that the model costs T(n) over the first n, those
// moments included. Exact for a linear growth (SAGG-RIAC's), an
// overestimate for the k-NN's, which slows down.
double extrapolate_seconds(const std::vector<std::pair<std::int64_t, double>>& marks, double total);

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
