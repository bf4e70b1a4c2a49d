#pragma once
// Checks for integer options that CLI11 would otherwise bend: it reads "-1"
// into an unsigned seed as 2^64 - 1 and clamps a seed above 2^64 - 1, and
// its range checks print the bounds as 300-digit doubles. These refuse such
// values with a message in the options' own terms.
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

namespace tooluse::apps {

namespace detail {

// Whether `text` is a decimal integer in 0..max (no sign, no blanks).
inline bool unsigned_in_range(const std::string& text, std::uint64_t max) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  return !text.empty() && text[0] != '-' && text[0] != '+' && ec == std::errc() && ptr == end &&
         v <= max;
}

}  // namespace detail

// A seed: 0..18446744073709551615.
inline CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (detail::unsigned_in_range(value, std::numeric_limits<std::uint64_t>::max())) return "";
        return "a seed is an integer in 0..18446744073709551615, got '" + value + "'";
      },
      "SEED");
}

// A 0-based index that fits an int: 0..2147483647.
inline CLI::Validator index_validator(const std::string& what) {
  return CLI::Validator(
      [what](std::string& value) -> std::string {
        if (detail::unsigned_in_range(value,
                                      static_cast<std::uint64_t>(std::numeric_limits<int>::max()))) {
          return "";
        }
        return "a " + what + " is an index in 0.." +
               std::to_string(std::numeric_limits<int>::max()) + ", got '" + value + "'";
      },
      "INDEX");
}

// How many trials run at a time: 1..2147483647, or "auto" (all cores),
// read as 0. 0 and negative numbers are refused rather than taken for
// "all cores": a typo must not start a sweep on every core.
inline CLI::Validator jobs_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value == "auto") {
          value = "0";
          return "";
        }
        if (detail::unsigned_in_range(
                value, static_cast<std::uint64_t>(std::numeric_limits<int>::max())) &&
            value.find_first_not_of('0') != std::string::npos) {
          return "";
        }
        return "expected a number of trials at a time (1 or more) or 'auto' (all cores), got '" +
               value + "'";
      },
      "");  // the option's type_name says it: N|auto
}

}  // namespace tooluse::apps
