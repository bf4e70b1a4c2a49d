#include "learning/experiment/run_writer.h"

#include <fstream>
#include <ostream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace tooluse::learning {


namespace {

const char* phase(bool bootstrap) { return bootstrap ? "bootstrap" : "main"; }

}  // namespace

// Each table is streamed into its file rather than put together in memory
// first: H1's tables at 300 000 iterations are 10 MB of text, and as
// strings (a string stream grown by doubling, then copied out) they
// touched 28 MB of fresh pages, 7 200 page faults, at the trial's peak of
// memory (155 against 162 MB).
void write_tables(const Trial& trial, const std::filesystem::path& dir) {
  const TrialTables& t = trial.tables();
  {
    core::AtomicFile file(dir / "exploration.csv");
    std::ostream& s = file.stream();
    s << "iteration,space,cells,total,fraction\n";
    for (const ExplorationRow& row : t.exploration) {
      for (int k = 0; t.study_spaces && k < ExplorationMeasure::kSpaces; ++k) {
        s << row.iteration << ',' << ExplorationMeasure::names()[k] << ',' << row.cells[k] << ','
          << t.totals[k] << ',' << format_number(double(row.cells[k]) / double(t.totals[k]))
          << '\n';
      }
      // The condition's other goal spaces after the study's five.
      for (std::size_t k = 0; k < t.goal_spaces.size(); ++k) {
        s << row.iteration << ',' << t.goal_spaces[k] << ',' << row.goal_cells[k] << ','
          << t.goal_totals[k] << ','
          << format_number(double(row.goal_cells[k]) / double(t.goal_totals[k])) << '\n';
      }
    }
    file.commit();
  }
  {
    core::AtomicFile file(dir / "behaviours.csv");
    std::ostream& s = file.stream();
    s << "phase,iteration,hand,stick,object\n";
    for (const BehaviourRow& row : t.behaviours) {
      s << phase(row.bootstrap) << ',' << row.iteration << ',' << row.counts[0] << ','
        << row.counts[1] << ',' << row.counts[2] << '\n';
    }
    file.commit();
  }
  const std::vector<std::string> modules = trial.module_names();
  {
    core::AtomicFile file(dir / "interests.csv");
    std::ostream& s = file.stream();
    s << "iteration,module,interest\n";
    for (const InterestRow& row : t.interests) {
      for (std::size_t k = 0; k < row.interests.size(); ++k) {
        s << row.iteration << ',' << modules[k] << ',' << format_number(row.interests[k]) << '\n';
      }
    }
    file.commit();
  }
  {
    core::AtomicFile file(dir / "babbling.csv");
    std::ostream& s = file.stream();
    s << "iteration,module\n";
    for (std::size_t i = 0; i < t.babbling.size(); ++i) {
      s << i + 1 << ',' << (t.babbling[i] >= 0 ? modules[t.babbling[i]] : std::string()) << '\n';
    }
    file.commit();
  }
  {
    core::AtomicFile file(dir / "tool_choices.csv");
    std::ostream& s = file.stream();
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
    file.commit();
  }
  {
    core::AtomicFile file(dir / "sphere_positions.csv");
    std::ostream& s = file.stream();
    s << "phase,iteration,x,y,box\n";
    for (const SpherePositionRow& row : t.sphere_positions) {
      s << phase(row.bootstrap) << ',' << row.iteration << ',' << format_number(row.x) << ','
        << format_number(row.y) << ',' << row.box << '\n';
    }
    file.commit();
  }
}

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw core::InputError("cannot read '" + p.string() + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError("'" + p.string() + "' is not valid JSON: " + e.what());
  }
}

void write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  core::write_file_atomically(path, j.dump(2) + "\n");
}

}  // namespace tooluse::learning
