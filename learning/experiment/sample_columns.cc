#include "learning/experiment/sample_columns.h"

#include "core/atomic_file.h"
#include "sim/motor_columns.h"

namespace tooluse::learning {

namespace {

// `stem` + `suffix`, appended (GCC 12 warns of "literal" + std::string:
// -Wrestrict, a false positive of its string inlining).
std::string joined(std::string stem, const std::string& suffix) {
  stem += suffix;
  return stem;
}

}  // namespace

std::vector<std::string> sample_columns(const sim::SensoryLayout& layout, int motor_dims,
                                        int choice_dims) {
  std::vector<std::string> names = {"phase", "iteration", "module", "tool"};
  for (const std::string& m : sim::motor_column_names(motor_dims)) names.push_back(m);
  for (const std::string& s : layout.column_names()) names.push_back(s);
  for (int j = 0; j < layout.dims(); ++j) names.push_back(joined("g", std::to_string(j)));
  for (int j = 0; j < choice_dims; ++j) {
    names.push_back(joined(
        "tool_goal_", choice_dims == 2 ? std::string(j == 0 ? "x" : "y") : std::to_string(j + 1)));
  }
  return names;
}

void write_sample_columns(const std::filesystem::path& path,
                          const std::vector<std::string>& columns) {
  std::string text;
  for (const std::string& c : columns) {
    text += c;
    text += '\n';
  }
  core::write_file_atomically(path, text);
}

}  // namespace tooluse::learning
