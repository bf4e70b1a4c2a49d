#pragma once
// What CLI11 set aside as not its options, named first. CLI11 checks the
// required options before it reports the arguments it did not expect, so
// `tooluse run --conditon H1 ...` said "--condition is required": true, but
// the mistake is the misspelt option.
#include <string>

#include <CLI/CLI.hpp>

namespace tooluse::apps {

// After a failed parse of `app`: the first argument that CLI11 read as an
// option and that the command it was given to (tooluse, or its subcommand)
// does not have, with the nearest of that command's options:
// "unknown option '--conditon' (did you mean '--condition'?)". Empty if none
// (the mistake is then CLI11's to say). `--opt=value` is named as `--opt`;
// values and positional arguments are CLI11's to tell apart, as it does in
// parsing (a value beginning with '-' is taken by its option; "-1" alone is
// a number, not an option).
std::string unknown_option_message(const CLI::App& app);

}  // namespace tooluse::apps
