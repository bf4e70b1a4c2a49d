#pragma once
// Seeds are unsigned 64-bit integers; CLI11 would otherwise read "-1" into
// one as 2^64 - 1, silently. This validator refuses a sign.
#include <string>

#include <CLI/CLI.hpp>

namespace tooluse::apps {

inline CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const auto first = value.find_first_not_of(" \t");
        if (first != std::string::npos && (value[first] == '-' || value[first] == '+')) {
          return "a seed is an integer in 0..18446744073709551615, got '" + value + "'";
        }
        return "";
      },
      "SEED");
}

}  // namespace tooluse::apps
