// tooluse: the command line of the laboratory. Thin: every subcommand parses
// its options and calls the libraries; errors print one line and exit 1.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/unknown_option.h"
#include "core/error.h"
#include "core/host.h"
#include "core/realloc_buffer.h"
#include "sim/profile.h"

namespace {

// An installed tooluse (<prefix>/bin/tooluse) reads the assets installed
// beside it (<prefix>/share/tooluse/assets); a build tree reads the source
// tree's. $TOOLUSE_ASSETS overrides both.
void use_installed_assets() {
  const std::string self = tooluse::core::executable_path();
  if (self.empty()) return;
  const std::filesystem::path assets =
      std::filesystem::path(self).parent_path().parent_path() / "share/tooluse/assets";
  std::error_code ec;
  if (std::filesystem::exists(assets / "profiles", ec)) {
    tooluse::sim::set_default_assets_dir(assets.string());
  }
}

// What a command wrote on standard output must have reached it. Behind a
// redirection to a full disk (ENOSPC) the last buffered lines are written
// at exit, where a failure is silent: the command would exit 0 with a
// truncated file. So the buffer is flushed here and a failure is an error.
// (Into a closed pipe, a write ends the process with SIGPIPE first, as for
// any Unix tool.)
// `write_errno`: the errno of an earlier failed write, when the caller
// knows it (0: unknown).
int with_stdout_checked(int code, int write_errno = 0) {
  const bool failed_before = !std::cout;
  errno = 0;
  std::cout.flush();
  if (std::cout) return code;
  const int e = failed_before ? write_errno : errno;
  std::cerr << "tooluse: error: cannot write to standard output"
            << (e ? std::string(": ") + std::strerror(e) : "") << "\n";
  return code == 0 ? 1 : code;
}

}  // namespace

int main(int argc, char** argv) {
  // Every block of 1 MiB or more is mapped on its own and unmapped when
  // freed; smaller ones come from the heap. glibc's default raises this
  // threshold to the size of each large block freed (up to 32 MiB), after
  // which a trial's large arrays (its models' data, the nearest-neighbour
  // trees rebuilt as they merge) come from the heap, and the space they
  // free stays resident, fragmented: a fixed threshold took a 300
  // 000-iteration H1 trial's peak from 326 to 270 MB (docs/benchmarks.md,
  // 2026-12-15). It was 128 KiB until the trials' long arrays all grew by
  // moving their pages (core/realloc_buffer.h); then the blocks between
  // 128 KiB and 1 MiB were mostly the merges' short-lived trees and
  // scratch, each a fresh mapping whose every page was a fault (8.5 us on
  // the project's VM) instead of heap space reused: H1 -7 % CPU. 2 MiB
  // saved another 1-4 % but took the heaviest seeds' peaks to 192 MB, too
  // near the 200 MB a trial may use; at 1 MiB, at most 180 MB (50 trials
  // of five conditions; docs/benchmarks.md, 2026-12-23).
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(tooluse::core::kOwnMappingBytes));
  use_installed_assets();
  CLI::App app{
      "tooluse — curiosity-driven development of tool use (Forestier & Oudeyer 2016):\n"
      "a 2-D arm, two sticks, a sphere and ten boxes; learners that explore them."};
  app.require_subcommand(1);
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  tooluse::apps::add_execute_command(app);
  tooluse::apps::add_run_command(app, arguments);
  tooluse::apps::add_render_command(app);
  tooluse::apps::add_sweep_command(app);
  tooluse::apps::add_evaluate_command(app);
  tooluse::apps::add_report_command(app);
  tooluse::apps::add_conditions_command(app);
  app.set_version_flag("--version", std::string("tooluse ") + TOOLUSE_VERSION);
  if (argc > 1 && argv[1][0] != '-') {
    // CLI11 would say "A subcommand is required" of a misspelt one.
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      found = found || sub->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    if (!found) {
      std::cerr << "tooluse: error: unknown command '" << argv[1] << "' (known: " << known
                << ")\n";
      return 1;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    // --help, --version: printed, exit 0. Nothing else runs between, so a
    // failed write's errno is still there after it.
    errno = 0;
    const int code = app.exit(e);
    return with_stdout_checked(code, errno);
  } catch (const CLI::ParseError& e) {
    // One convention for every mistake (README): one line, exit 1. A
    // misspelt option first: CLI11 would name a required option it hid.
    std::string where = "tooluse";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    const std::string unknown = tooluse::apps::unknown_option_message(app);
    std::cerr << "tooluse: error: " << (unknown.empty() ? std::string(e.what()) : unknown) << " ("
              << where << " --help lists the options)\n";
    return 1;
  } catch (const tooluse::core::InputError& e) {
    std::cerr << "tooluse: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tooluse: internal error: " << e.what() << "\n";
    return 3;
  }
  return with_stdout_checked(0);
}
