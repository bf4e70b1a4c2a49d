#include "learning/experiment/experiment.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "learning/experiment/checkpoint.h"
#include "learning/experiment/run_session.h"

namespace tooluse::learning {

namespace fs = std::filesystem;

nlohmann::json run_config_json(const Trial& trial, const RunOptions& options) {
  nlohmann::json j = trial.resolved_json();
  j["log_samples"] = options.log_samples;
  return j;
}

bool run_finished(const fs::path& out) {
  return fs::exists(out / "provenance.json") && !fs::exists(Checkpoint::folder(out));
}

RunResult run_experiment(const RunOptions& options) {
  RunSession session(options);
  while (!session.complete()) {
    session.step();
    if (options.stop_after > 0 && session.trial().completed() >= options.stop_after &&
        !session.complete()) {
      break;
    }
  }
  return session.result();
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
