// `tooluse report DIR`: the figures and statistics of a sweep. The report
// itself is Python (apps/report/tooluse_report: pandas, matplotlib, scipy);
// this command finds it and Debian's interpreter and runs it.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "core/host.h"
#include "sim/profile.h"

namespace tooluse::apps {

namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::string dir;
  std::string out;
  std::string reference;  // --reference COND
  std::string pairs;      // --pairs A:B,C:D
};

// The folder holding the tooluse_report package: $TOOLUSE_REPORT_PATH, else
// <prefix>/share/tooluse/report beside an installed binary, else the source tree.
std::string report_package_dir() {
  if (const char* env = std::getenv("TOOLUSE_REPORT_PATH"); env && *env) return env;
  if (const std::string self = core::executable_path(); !self.empty()) {
    fs::path installed = fs::path(self).parent_path().parent_path() / "share/tooluse/report";
    if (fs::exists(installed / "tooluse_report")) return installed.string();
  }
  return TOOLUSE_REPORT_DIR;
}

void run_report(const ReportOptions& o) {
  const std::string package = report_package_dir();
  if (!fs::exists(fs::path(package) / "tooluse_report" / "report.py")) {
    throw core::InputError("the report code is not found in '" + package +
                           "' (set TOOLUSE_REPORT_PATH to the folder holding tooluse_report)");
  }
  const std::string self = core::executable_path();
  std::vector<std::string> args = {TOOLUSE_PYTHON, "-m", "tooluse_report", o.dir};
  if (!o.out.empty()) args.insert(args.end(), {"--out", o.out});
  if (!o.reference.empty()) args.insert(args.end(), {"--reference", o.reference});
  if (!o.pairs.empty()) args.insert(args.end(), {"--pairs", o.pairs});
  if (!self.empty()) args.insert(args.end(), {"--tooluse", self});
  args.insert(args.end(), {"--assets", sim::assets_dir()});  // the authors' reference data
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const char* old = std::getenv("PYTHONPATH");
  std::string path = package + (old && *old ? ":" + std::string(old) : "");
  const pid_t pid = fork();
  if (pid < 0) throw core::InputError(std::string("cannot start the report: ") + strerror(errno));
  if (pid == 0) {
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "tooluse: error: cannot run %s: %s\n", argv[0], strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    // The report printed its own error; exit non-zero without another line.
    std::exit(WIFEXITED(status) ? WEXITSTATUS(status) : 1);
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Figures and statistics of the runs under a folder (report.md with PNGs)");
  cmd->footer(
      "Reads every finished run under DIR (any folder with config.json and exploration.csv)\n"
      "and writes REPORT/report.md (default REPORT = DIR/report): Fig. 1 (the scene), Fig. 3\n"
      "(exploration), Fig. 4 (interests and sphere positions of one H1 trial), Fig. 5 (tool\n"
      "choice, H1 beside H1-CL), the behaviour waves, the final exploration table and the\n"
      "Mann-Whitney U tests, and CSV copies of the tables. Runs with different profiles\n"
      "(their values, not their names), engines, contact modes, learning rules, interest\n"
      "measures or iteration counts are reported as separate settings and compared; two\n"
      "conditions of one name that are not the same are reported apart, and a trial found\n"
      "twice is counted once. The tests: the draft's pairs where its conditions ran and\n"
      "every pair with another condition, or --reference COND (every condition against\n"
      "it), or --pairs A:B,C:D; Holm over the pairs of each space.");
  cmd->add_option("dir", o->dir, "folder holding the run folders (a sweep's --out)")
      ->required();
  cmd->add_option("--out", o->out,
                  "report folder (default: DIR/report, or DIR-report beside a single run "
                  "folder DIR): new, empty, or a report folder, replaced whole; never the "
                  "input folder, a folder holding it or a user's");
  cmd->add_option("--reference", o->reference,
                  "test every condition against this one (a condition's name as the report "
                  "shows it)");
  cmd->add_option("--pairs", o->pairs, "test these pairs of conditions: A:B,C:D")
      ->excludes("--reference");
  cmd->callback([o] { run_report(*o); });
}

}  // namespace tooluse::apps
