#pragma once
// The subcommands of `tooluse`; each registers its options and its callback.
#include <CLI/CLI.hpp>

namespace tooluse::apps {

void add_execute_command(CLI::App& app);

}  // namespace tooluse::apps
