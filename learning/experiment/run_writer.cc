#include "learning/experiment/run_writer.h"

#include <charconv>
#include <sstream>

#include "core/atomic_file.h"

namespace tooluse::learning {

std::string format_number(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

const char* phase(bool bootstrap) { return bootstrap ? "bootstrap" : "main"; }

void write_table(const std::filesystem::path& path, const std::string& text) {
  core::write_file_atomically(path, text);
}

}  // namespace

void write_tables(const Trial& trial, const std::filesystem::path& dir) {
  const TrialTables& t = trial.tables();
  {
    std::ostringstream s;
    s << "iteration,space,cells,total,fraction\n";
    for (const ExplorationRow& row : t.exploration) {
      for (int k = 0; k < ExplorationMeasure::kSpaces; ++k) {
        s << row.iteration << ',' << ExplorationMeasure::names()[k] << ',' << row.cells[k] << ','
          << t.totals[k] << ',' << format_number(double(row.cells[k]) / double(t.totals[k]))
          << '\n';
      }
    }
    write_table(dir / "exploration.csv", s.str());
  }
  {
    std::ostringstream s;
    s << "phase,iteration,hand,stick,object\n";
    for (const BehaviourRow& row : t.behaviours) {
      s << phase(row.bootstrap) << ',' << row.iteration << ',' << row.counts[0] << ','
        << row.counts[1] << ',' << row.counts[2] << '\n';
    }
    write_table(dir / "behaviours.csv", s.str());
  }
  const std::vector<std::string> modules = trial.module_names();
  {
    std::ostringstream s;
    s << "iteration,module,interest\n";
    for (const InterestRow& row : t.interests) {
      for (std::size_t k = 0; k < row.interests.size(); ++k) {
        s << row.iteration << ',' << modules[k] << ',' << format_number(row.interests[k]) << '\n';
      }
    }
    write_table(dir / "interests.csv", s.str());
  }
  {
    std::ostringstream s;
    s << "iteration,module\n";
    for (std::size_t i = 0; i < t.babbling.size(); ++i) {
      s << i + 1 << ',' << (t.babbling[i] >= 0 ? modules[t.babbling[i]] : std::string()) << '\n';
    }
    write_table(dir / "babbling.csv", s.str());
  }
  {
    std::ostringstream s;
    // The column names of the study's plane (S_Object: x, y), else 1-based.
    std::size_t dims = t.choices.empty() ? 2 : t.choices.front().point.size();
    s << "iteration,tool";
    for (std::size_t j = 0; j < dims; ++j) {
      s << ",goal_" << (dims == 2 ? std::string(j == 0 ? "x" : "y") : std::to_string(j + 1));
    }
    s << '\n';
    for (const ChoiceRow& row : t.choices) {
      s << row.iteration << ',' << t.choice_names.at(row.choice);
      for (double v : row.point) s << ',' << format_number(v);
      s << '\n';
    }
    write_table(dir / "tool_choices.csv", s.str());
  }
  {
    std::ostringstream s;
    s << "phase,iteration,x,y,box\n";
    for (const SpherePositionRow& row : t.sphere_positions) {
      s << phase(row.bootstrap) << ',' << row.iteration << ',' << format_number(row.x) << ','
        << format_number(row.y) << ',' << row.box << '\n';
    }
    write_table(dir / "sphere_positions.csv", s.str());
  }
}

void write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  core::write_file_atomically(path, j.dump(2) + "\n");
}

}  // namespace tooluse::learning
