#include "apps/unknown_option.h"

#include <cctype>
#include <vector>

#include "core/nearest_name.h"

namespace tooluse::apps {

namespace {

// As CLI11 classifies an argument (detail::split_long, split_short): "--x"
// and "-x" are options, "-1" and "-.5" ... are not when no option is named
// so (none is here), nor "-" and "--".
bool looks_like_an_option(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return false;
  if (arg[1] == '-') return arg.size() > 2 && arg[2] != '-' && arg[2] != '=';
  return std::isdigit(static_cast<unsigned char>(arg[1])) == 0 && arg[1] != '.';
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app.get_options()) {
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : opt->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::string message_for(const CLI::App& app) {
  for (const std::string& arg : app.remaining(false)) {
    if (!looks_like_an_option(arg)) continue;
    const std::string name = arg.substr(0, arg.find('='));
    return "unknown option '" + name + "'" + core::did_you_mean(name, option_names(app));
  }
  return "";
}

}  // namespace

std::string unknown_option_message(const CLI::App& app) {
  // tooluse's own options come before the subcommand's on the line.
  std::string m = message_for(app);
  for (const CLI::App* sub : app.get_subcommands()) {
    if (!m.empty()) break;
    m = message_for(*sub);
  }
  return m;
}

}  // namespace tooluse::apps
