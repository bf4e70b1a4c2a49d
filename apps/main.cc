// tooluse: the command line of the laboratory. Thin: every subcommand parses
// its options and calls the libraries; errors print one line and exit 1.
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "tooluse — curiosity-driven development of tool use (Forestier & Oudeyer 2016):\n"
      "a 2-D arm, two sticks, a sphere and ten boxes; learners that explore them."};
  app.require_subcommand(1);
  tooluse::apps::add_execute_command(app);
  tooluse::apps::add_run_command(app);
  tooluse::apps::add_render_command(app);
  tooluse::apps::add_sweep_command(app);
  tooluse::apps::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tooluse::core::InputError& e) {
    std::cerr << "tooluse: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tooluse: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
