#pragma once
// The subcommands of `tooluse`; each registers its options and its callback.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace tooluse::apps {

void add_execute_command(CLI::App& app);
// `arguments`: the command line after the program's name, as given (a
// stopped run prints them back, with --resume, as the command that goes on).
void add_run_command(CLI::App& app, const std::vector<std::string>& arguments);
void add_render_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_conditions_command(CLI::App& app);

}  // namespace tooluse::apps
