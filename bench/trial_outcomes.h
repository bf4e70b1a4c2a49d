#pragma once
// The outcomes of a real trial in one sensory space, the benchmarks' data of
// the study's shape (most values exact and shared: the gripper at +-1, the
// sticks and the sphere at rest, box ids): the first 100 000 iterations of
// the condition, seed 1, analytic engine, computed once per (condition,
// space) for the whole benchmark binary.
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "learning/experiment/trial.h"
#include "learning/models/space.h"

namespace tooluse::bench {

struct SpaceData {
  learning::SpaceDef space;
  std::vector<double> points;  // flat, iteration order
  std::size_t count = 0;
};

inline const SpaceData& space_data(const char* condition, const char* space) {
  static std::map<std::pair<std::string, std::string>, SpaceData> cache;
  auto [it, fresh] = cache.try_emplace({condition, space});
  if (!fresh) return it->second;
  learning::TrialConfig c;
  c.condition = condition;
  c.iterations = 100000;
  c.seed = 1;
  learning::Trial t(c);
  SpaceData& d = it->second;
  d.space = learning::sensory_space(t.environment().layout(), space);
  const std::vector<int> columns = d.space.columns();
  while (!t.finished()) {
    t.step();
    for (int j : columns) d.points.push_back(t.last().sensory[j]);
    ++d.count;
  }
  return d;
}

}  // namespace tooluse::bench
