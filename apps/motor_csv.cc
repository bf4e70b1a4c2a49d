#include "apps/motor_csv.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <utility>

#include "core/error.h"
#include "sim/motor_columns.h"

namespace tooluse::apps {

using core::InputError;

namespace {

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The two messages parse_motor_line and check_motor_values share.
InputError not_finite(const std::string& where, int index, std::string_view text) {
  return InputError(where + "value " + std::to_string(index) + " '" + std::string(text) +
                    "' is not finite (NaN and infinity are not motor values)");
}

InputError wrong_count(const std::string& where, int dims, std::size_t found) {
  return InputError(where + "expected " + std::to_string(dims) + " motor values, found " +
                    std::to_string(found));
}

// Parses into `values` (cleared first); the location is only built for a
// message, so a good line costs no string work.
void parse_into(std::string_view text, const std::string& source, int line, int dims,
                std::vector<double>& values) {
  values.clear();
  auto where = [&] { return source + ":" + std::to_string(line) + ": "; };
  std::size_t start = 0;
  int index = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view field =
        trim(text.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                 : comma - start));
    ++index;
    double v = 0;
    const char* first = field.data();
    const char* last = field.data() + field.size();
    if (!field.empty() && *first == '+') ++first;  // from_chars rejects a leading '+'
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) {
      throw InputError(where() + "value " + std::to_string(index) + " '" + std::string(field) +
                       "' is out of range");
    }
    if (field.empty() || ec != std::errc() || ptr != last) {
      throw InputError(where() + "value " + std::to_string(index) + " '" + std::string(field) +
                       "' is not a number");
    }
    if (!std::isfinite(v)) throw not_finite(where(), index, field);
    values.push_back(v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(values.size()) != dims) throw wrong_count(where(), dims, values.size());
}

// Whether the line's first field is not even the start of a number (a
// name: the line is a header).
bool begins_with_a_name(std::string_view text) {
  const std::string_view field = trim(text.substr(0, text.find(',')));
  double v = 0;
  const char* first = field.data();
  if (!field.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, field.data() + field.size(), v);
  return !field.empty() && ec == std::errc::invalid_argument;
}

}  // namespace

std::vector<double> parse_motor_line(const std::string& text, const std::string& source, int line,
                                     int dims) {
  std::vector<double> values;
  parse_into(text, source, line, dims, values);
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
  // The whole input at once, then lines as views: no copy per line.
  std::string all;
  {
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) all.append(buf, in.gcount());
  }
  if (in.bad()) throw InputError(source + ": read error");
  std::vector<MotorRow> rows;
  int line = 0;
  // The first line that is not a comment or blank may be the motor header
  // tooluse writes (sim/motor_columns.h), exactly; any other line of names
  // there is refused, saying which header is meant.
  bool first = true;
  const std::string header = sim::motor_header(dims);
  for (std::size_t at = 0; at < all.size();) {
    std::size_t end = all.find('\n', at);
    if (end == std::string::npos) end = all.size();
    std::string_view text(all.data() + at, end - at);
    at = end + 1;
    ++line;
    if (const std::size_t hash = text.find('#'); hash != std::string_view::npos) {
      text = text.substr(0, hash);
    }
    if (trim(text).empty()) continue;
    if (std::exchange(first, false)) {
      if (trim(text) == header) continue;
      if (begins_with_a_name(text)) {
        throw InputError(source + ":" + std::to_string(line) + ": value 1 '" +
                         std::string(trim(text.substr(0, text.find(',')))) +
                         "' is not a number (a first line of column names must be the motor "
                         "header '" +
                         header + "')");
      }
    }
    MotorRow row{line, {}};
    row.values.reserve(static_cast<std::size_t>(dims));
    parse_into(text, source, line, dims, row.values);
    rows.push_back(std::move(row));
  }
  return rows;
}

void append_number(std::string& out, double v) {
  char buf[32];
  // As printf's %.17g, which it is specified to equal, without its cost.
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  out.append(buf, r.ptr);
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace tooluse::apps
