#include "learning/models/space.h"

#include <cassert>
#include <cmath>

#include "core/error.h"

namespace tooluse::learning {

double SpaceDef::diagonal() const {
  double s = 0;
  for (const auto& b : bounds) s += b.width() * b.width();
  return std::sqrt(s);
}

std::vector<int> SpaceDef::columns() const {
  if (!contiguous()) return gathered;
  std::vector<int> c(size);
  for (int j = 0; j < size; ++j) c[j] = offset + j;
  return c;
}

std::span<const double> SpaceDef::values(std::span<const double> motor,
                                         std::span<const double> sensory,
                                         std::vector<double>& scratch) const {
  const std::span<const double> v = this->motor ? motor : sensory;
  if (contiguous()) return v.subspan(offset, size);
  scratch.resize(gathered.size());
  for (std::size_t j = 0; j < gathered.size(); ++j) scratch[j] = v[gathered[j]];
  return scratch;
}

SpaceDef motor_space(int dims) {
  SpaceDef s;
  s.name = "motor";
  s.motor = true;
  s.size = dims;
  s.bounds.assign(dims, sim::Interval{-1.0, 1.0});
  return s;
}

SpaceDef sensory_space(const sim::SensoryLayout& layout, const std::string& name) {
  SpaceDef s;
  s.name = name;
  if (name == "sensory") {
    s.size = layout.dims();
  } else {
    std::size_t start = 0;
    while (true) {
      const std::size_t plus = name.find('+', start);
      const sim::Space& sp = layout.space(name.substr(start, plus - start));
      if (start == 0) {
        s.offset = sp.offset;
      } else if (sp.offset != s.offset + s.size) {
        throw core::InputError("space '" + name + "': '" + sp.name +
                               "' does not follow the spaces before it in the sensory vector");
      }
      s.size += sp.size;
      if (plus == std::string::npos) break;
      start = plus + 1;
    }
  }
  s.bounds.assign(layout.bounds().begin() + s.offset, layout.bounds().begin() + s.offset + s.size);
  return s;
}

SpaceDef sensory_columns(const sim::SensoryLayout& layout, const std::string& name,
                         const std::vector<int>& columns) {
  assert(!columns.empty());
  SpaceDef s;
  s.name = name;
  s.offset = columns.front();
  s.size = static_cast<int>(columns.size());
  bool run = true;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    run = run && columns[j] == s.offset + static_cast<int>(j);
    s.bounds.push_back(layout.bounds().at(columns[j]));
  }
  if (!run) s.gathered = columns;
  return s;
}

double squared_distance(std::span<const double> a, std::span<const double> b) {
  assert(a.size() == b.size());
  double s = 0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    const double d = a[j] - b[j];
    s += d * d;
  }
  return s;
}

double distance(std::span<const double> a, std::span<const double> b) {
  return std::sqrt(squared_distance(a, b));
}

}  // namespace tooluse::learning
