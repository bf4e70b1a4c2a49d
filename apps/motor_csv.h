#pragma once
// Motor vectors as CSV text: one vector a line, numbers separated by commas,
// '#' comments and blank lines allowed, and tooluse's motor header first.
// Errors name the source, the line and the value ("moves.csv:7: value 3
// 'abc' is not a number").
#include <istream>
#include <span>
#include <string>
#include <vector>

namespace tooluse::apps {

struct MotorRow {
  int line = 0;  // 1-based line number in the source
  std::vector<double> values;
};

// Reads every row; each must have exactly `dims` finite numbers. The first
// line that is not a comment or blank may be the motor header that tooluse
// writes, "m0,m1,...,m11" (sim/motor_columns.h): that line exactly, and
// there only.
std::vector<MotorRow> read_motor_rows(std::istream& in, const std::string& source, int dims);

// Parses one line's numbers (no comment handling); throws InputError with
// source:line on a non-number, NaN, infinity or a wrong count.
std::vector<double> parse_motor_line(const std::string& text, const std::string& source, int line,
                                     int dims);

// Checks motor values that arrive as numbers rather than text (the Python
// module's arrays) with parse_motor_line's messages, `where` in place of
// source:line: "<where>: expected 12 motor values, found 11",
// "<where>: value 3 'nan' is not finite (NaN and infinity are not motor values)".
void check_motor_values(std::span<const double> values, const std::string& where, int dims);

// Formats a double with 17 significant digits (round-trips exactly), as
// printf's "%.17g".
std::string format_number(double v);
void append_number(std::string& out, double v);

}  // namespace tooluse::apps
