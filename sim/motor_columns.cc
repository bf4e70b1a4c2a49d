#include "sim/motor_columns.h"

#include <utility>

namespace tooluse::sim {

std::vector<std::string> motor_column_names(int motor_dims) {
  std::vector<std::string> names;
  for (int j = 0; j < motor_dims; ++j) {
    // Appended, not "m" + to_string(j): GCC 12 warns of that (-Wrestrict,
    // a false positive of its string inlining).
    std::string name = "m";
    name += std::to_string(j);
    names.push_back(std::move(name));
  }
  return names;
}

std::string motor_header(int motor_dims) {
  std::string line;
  for (const std::string& name : motor_column_names(motor_dims)) {
    if (!line.empty()) line += ',';
    line += name;
  }
  return line;
}

}  // namespace tooluse::sim
