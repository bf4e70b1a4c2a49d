// `tooluse execute`: motor vectors in (CSV), sensory vectors out (CSV).
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "apps/commands.h"
#include "apps/environment_options.h"
#include "apps/motor_csv.h"
#include "core/error.h"
#include "core/output_file.h"

namespace tooluse::apps {

namespace {

struct ExecuteOptions {
  EnvironmentOptions environment;
  std::string input;   // empty: stdin
  std::string output;  // empty: stdout
  bool final_state = false;
  bool header = false;
  std::uint64_t seed = 0;
};

void write_header(std::ostream& out, const sim::Environment& env, bool final_state) {
  bool first = true;
  for (const auto& name : env.layout().column_names()) {
    out << (first ? "" : ",") << name;
    first = false;
  }
  if (final_state) {
    for (const std::string& name : env.final_column_names()) out << "," << name;
  }
  out << "\n";
}

// Whether the file at `path` is one execute wrote, which --output may
// replace: empty (no movement), or its first line is a header line of
// `env`'s (with or without the final-state columns) or a line of as many
// numbers as execute writes (25, or 35 with --final-state).
bool written_by_execute(const std::filesystem::path& path, const sim::Environment& env) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return in.eof() && !in.bad();  // an empty file
  for (bool final_state : {false, true}) {
    std::ostringstream header;
    write_header(header, env, final_state);
    if (line + "\n" == header.str()) return true;
  }
  std::size_t fields = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string field = line.substr(start, comma == std::string::npos ? std::string::npos
                                                                           : comma - start);
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(v)) return false;
    ++fields;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const std::size_t dims = static_cast<std::size_t>(env.layout().dims());
  return fields == dims || fields == dims + env.final_column_names().size();
}

// Executes every row and writes its outcome line to `out`, a chunk of about
// 1 MiB at a time. (Putting all the text together first, 79 MB for 200 000
// movements, cost a page fault for each of its pages before the kernel
// copied it again into the file: docs/benchmarks.md.)
void write_outcomes(std::ostream& out, sim::Environment& env, const std::vector<MotorRow>& rows,
                    bool final_state) {
  constexpr std::size_t kChunk = std::size_t(1) << 20;
  std::string text;
  text.reserve(kChunk + 4096);
  sim::Outcome outcome;
  for (const MotorRow& row : rows) {
    env.execute(row.values, false, outcome);
    bool first = true;
    for (double v : outcome.sensory) {
      if (!first) text += ',';
      append_number(text, v);
      first = false;
    }
    if (final_state) {
      for (double v : env.final_columns(outcome)) {
        text += ',';
        append_number(text, v);
      }
    }
    text += '\n';
    if (text.size() >= kChunk) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      // A failed write (a full disk) ends it here: no more movements are
      // computed, and errno is still the write's for standard output's
      // message (an AtomicFile keeps its own: core/atomic_file.h).
      if (!out) return;
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void run_execute(const ExecuteOptions& o) {
  sim::Environment env = o.environment.make();
  env.seed(o.seed);
  std::vector<MotorRow> rows;
  if (o.input.empty()) {
    rows = read_motor_rows(std::cin, "<stdin>", env.motor_dims());
  } else {
    std::ifstream in(o.input);
    if (!in) throw core::InputError("cannot read '" + o.input + "'");
    rows = read_motor_rows(in, o.input, env.motor_dims());
  }
  // The input is read and checked whole before the first movement, so a
  // malformed line leaves no output; --output appears only complete (a
  // temporary, renamed when written).
  if (o.output.empty()) {
    // Standard output redirected to a full disk fails like --output does,
    // with the failed write's errno (main() checks every command's
    // standard output as well, but after the errno is gone).
    errno = 0;
    if (o.header) write_header(std::cout, env, o.final_state);
    write_outcomes(std::cout, env, rows, o.final_state);
    std::cout.flush();
    if (!std::cout) {
      throw core::InputError(std::string("cannot write to standard output: ") +
                             (errno ? std::strerror(errno) : "write error"));
    }
    return;
  }
  core::OutputFile file(
      o.output, "--output",
      [&env](const std::filesystem::path& p) { return written_by_execute(p, env); },
      "a file written by tooluse execute (empty, or its header or a line of outcomes first)");
  if (o.header) write_header(file.stream(), env, o.final_state);
  write_outcomes(file.stream(), env, rows, o.final_state);
  file.commit();
}

}  // namespace

void add_execute_command(CLI::App& app) {
  auto options = std::make_shared<ExecuteOptions>();
  CLI::App* cmd =
      app.add_subcommand("execute", "Execute motor vectors, print their sensory vectors (CSV)");
  cmd->footer(
      "Input: CSV, one motor vector (12 numbers in [-1,1] in the built-in profiles) a line;\n"
      "'#' comments and blank lines allowed, and as the first line the motor header\n"
      "m0,m1,...,m11 (the motor columns' names in samples.columns.txt). Output: one CSV line\n"
      "of the sensory vector (17 significant digits) per movement: under paper and\n"
      "cogsci2016 25 numbers (hand x, y, gripper at the 3 sample steps, stick 1 and 2 far\n"
      "ends, sphere x, y, box id, distance to the nearest box), under another scene its\n"
      "elements' (docs/scenes.md); --header names them. A malformed line stops the command\n"
      "with its line number;\n"
      "--output is then not created. --output replaces only a file execute wrote (it\n"
      "writes into a device or FIFO).\n"
      "Example: tooluse execute --profile cogsci2016 --final-state < moves.csv");
  options->environment.add_to(*cmd);
  cmd->add_option("--input", options->input, "motor vectors CSV file (default: stdin)");
  cmd->add_option("--output", options->output, "output CSV file (default: stdout)");
  cmd->add_flag("--final-state", options->final_state,
                "append the final-state columns: hand x,y, each stick's far end x,y, each "
                "object's x,y, held (bit i: stick i+1; 0 none, 1, 2, 3 both), box id (if boxes)");
  cmd->add_option("--seed", options->seed,
                  "seed of the scene's random draws (distractors' walks, noise options); the "
                  "movements of one command go on along one stream. No effect in a scene that "
                  "draws nothing (paper, cogsci2016)");
  cmd->add_flag("--header", options->header, "write a header line with the column names");
  cmd->callback([options] { run_execute(*options); });
}

}  // namespace tooluse::apps
