#pragma once
// The subcommands of `tooluse`; each registers its options and its callback.
#include <CLI/CLI.hpp>

namespace tooluse::apps {

void add_execute_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_conditions_command(CLI::App& app);

}  // namespace tooluse::apps
