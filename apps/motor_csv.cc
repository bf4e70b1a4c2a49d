#include "apps/motor_csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"

namespace tooluse::apps {

using core::InputError;

namespace {

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// The two messages parse_motor_line and check_motor_values share.
InputError not_finite(const std::string& where, int index, const std::string& text) {
  return InputError(where + "value " + std::to_string(index) + " '" + text +
                    "' is not finite (NaN and infinity are not motor values)");
}

InputError wrong_count(const std::string& where, int dims, std::size_t found) {
  return InputError(where + "expected " + std::to_string(dims) + " motor values, found " +
                    std::to_string(found));
}

}  // namespace

std::vector<double> parse_motor_line(const std::string& text, const std::string& source, int line,
                                     int dims) {
  std::vector<double> values;
  std::string where = source + ":" + std::to_string(line) + ": ";
  std::size_t start = 0;
  int index = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    std::string field =
        trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    ++index;
    double v = 0;
    const char* first = field.data();
    const char* last = field.data() + field.size();
    if (!field.empty() && *first == '+') ++first;  // from_chars rejects a leading '+'
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) {
      throw InputError(where + "value " + std::to_string(index) + " '" + field +
                       "' is out of range");
    }
    if (field.empty() || ec != std::errc() || ptr != last) {
      throw InputError(where + "value " + std::to_string(index) + " '" + field +
                       "' is not a number");
    }
    if (!std::isfinite(v)) throw not_finite(where, index, field);
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(values.size()) != dims) throw wrong_count(where, dims, values.size());
  return values;
}

void check_motor_values(std::span<const double> values, const std::string& where, int dims) {
  const std::string prefix = where + ": ";
  if (static_cast<int>(values.size()) != dims) throw wrong_count(prefix, dims, values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw not_finite(prefix, static_cast<int>(i) + 1, format_number(values[i]));
    }
  }
}

std::vector<MotorRow> read_motor_rows(std::istream& in, const std::string& source, int dims) {
  std::vector<MotorRow> rows;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (std::size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    if (trim(text).empty()) continue;
    rows.push_back({line, parse_motor_line(text, source, line, dims)});
  }
  if (in.bad()) throw InputError(source + ": read error");
  return rows;
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace tooluse::apps
