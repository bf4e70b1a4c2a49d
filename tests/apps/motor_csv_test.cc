#include "apps/motor_csv.h"

#include <gtest/gtest.h>
#include <random>
#include <cstring>
#include <cstdio>
#include <cmath>

#include <limits>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace tooluse::apps {
namespace {

std::string error_of(const std::string& text, int dims = 3) {
  std::istringstream in(text);
  try {
    read_motor_rows(in, "m.csv", dims);
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

TEST(MotorCsv, ReadsRowsSkippingCommentsAndBlankLines) {
  std::istringstream in("# header comment\n\n0.1, -0.2,0.3\n  \n1,+2,3e-1 # trailing\n");
  auto rows = read_motor_rows(in, "m.csv", 3);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 3);
  EXPECT_EQ(rows[0].values, (std::vector<double>{0.1, -0.2, 0.3}));
  EXPECT_EQ(rows[1].line, 5);
  EXPECT_EQ(rows[1].values, (std::vector<double>{1, 2, 0.3}));
}

TEST(MotorCsv, CrLfLineEndingsAreAccepted) {
  std::istringstream in("1,2,3\r\n4,5,6\r\n");
  EXPECT_EQ(read_motor_rows(in, "m.csv", 3).size(), 2u);
}

TEST(MotorCsv, EachMalformedLineNamesItsLineAndValue) {
  EXPECT_EQ(error_of("1,2,3\n1,2\n"), "m.csv:2: expected 3 motor values, found 2");
  EXPECT_EQ(error_of("1,2,3,4\n"), "m.csv:1: expected 3 motor values, found 4");
  EXPECT_EQ(error_of("\n1,abc,3\n"), "m.csv:2: value 2 'abc' is not a number");
  EXPECT_EQ(error_of("1,,3\n"), "m.csv:1: value 2 '' is not a number");
  EXPECT_EQ(error_of("1,2,3x\n"), "m.csv:1: value 3 '3x' is not a number");
  EXPECT_EQ(error_of("nan,2,3\n"),
            "m.csv:1: value 1 'nan' is not finite (NaN and infinity are not motor values)");
  EXPECT_EQ(error_of("1,-inf,3\n"),
            "m.csv:1: value 2 '-inf' is not finite (NaN and infinity are not motor values)");
  EXPECT_EQ(error_of("1,2,1e999\n"), "m.csv:1: value 3 '1e999' is out of range");
  EXPECT_EQ(error_of("1 2 3\n"), "m.csv:1: value 1 '1 2 3' is not a number");
}

// The motor columns' names, as tooluse writes them (samples.columns.txt,
// sim/motor_columns.h), are accepted as the first line: that exact line,
// there only.
TEST(MotorCsv, TheMotorHeaderIsAcceptedAsTheFirstLine) {
  std::istringstream plain("m0,m1,m2\n0.1,0.2,0.3\n");
  auto rows = read_motor_rows(plain, "m.csv", 3);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[0].values, (std::vector<double>{0.1, 0.2, 0.3}));
  std::istringstream after_comments("# motor vectors\n\nm0,m1,m2 # the header\r\n1,2,3\r\n");
  rows = read_motor_rows(after_comments, "m.csv", 3);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].line, 4);
  std::istringstream only("m0,m1,m2\n");
  EXPECT_TRUE(read_motor_rows(only, "m.csv", 3).empty());
}

TEST(MotorCsv, NoOtherHeaderAndNoHeaderElsewhere) {
  const std::string hint = " (a first line of column names must be the motor header 'm0,m1,m2')";
  EXPECT_EQ(error_of("1,2,3\nm0,m1,m2\n"), "m.csv:2: value 1 'm0' is not a number");
  EXPECT_EQ(error_of("m0,m1,m2\nm0,m1,m2\n"), "m.csv:2: value 1 'm0' is not a number");
  EXPECT_EQ(error_of("m1,m2,m3\n1,2,3\n"), "m.csv:1: value 1 'm1' is not a number" + hint);
  EXPECT_EQ(error_of("M0,M1,M2\n"), "m.csv:1: value 1 'M0' is not a number" + hint);
  EXPECT_EQ(error_of("m0, m1, m2\n"), "m.csv:1: value 1 'm0' is not a number" + hint);
  EXPECT_EQ(error_of("m0,m1\n"), "m.csv:1: value 1 'm0' is not a number" + hint);
  EXPECT_EQ(error_of("m0,m1,m2,m3\n"), "m.csv:1: value 1 'm0' is not a number" + hint);
  EXPECT_EQ(error_of("\"m0\",\"m1\",\"m2\"\n"), "m.csv:1: value 1 '\"m0\"' is not a number" + hint);
  EXPECT_EQ(error_of("hand_x_12,hand_x_25,hand_x_37\n"),
            "m.csv:1: value 1 'hand_x_12' is not a number" + hint);
  EXPECT_EQ(error_of("1,abc,3\n"), "m.csv:1: value 2 'abc' is not a number") << "not a header";
}

TEST(MotorCsv, SeventeenDigitsRoundTrip) {
  for (double v : {0.1, -1.1742640687119286, 1e-300, 123456789.123456789}) {
    EXPECT_EQ(std::stod(format_number(v)), v);
  }
  EXPECT_EQ(format_number(0.1), "0.10000000000000001");
}

// The fast formatter writes what printf's "%.17g" wrote (the output of
// `tooluse execute` is unchanged byte for byte), on every kind of double.
TEST(MotorCsv, FormattingIsPrintfs17g) {
  std::mt19937_64 rng(3);
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.3, 1.2, 25.0, 1e17, 1e-5, 1e-320,
                                5e-324, 1.7976931348623157e308, 123456789012345678.0};
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 20000; ++i) values.push_back(u(rng));
  for (int i = 0; i < 20000; ++i) {
    double d;
    const std::uint64_t bits = rng();
    std::memcpy(&d, &bits, sizeof d);
    if (std::isfinite(d)) values.push_back(d);
  }
  for (double v : values) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    ASSERT_EQ(format_number(v), buf);
  }
  std::string appended = "x";
  append_number(appended, 0.5);
  EXPECT_EQ(appended, "x0.5");
}

TEST(MotorCsv, LinesWithoutAFinalNewlineAndWithCarriageReturns) {
  std::istringstream in("1,2,3\r\n# c\n\n4,5,6");
  auto rows = read_motor_rows(in, "m.csv", 3);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].line, 4);
  EXPECT_EQ(rows[1].values, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(rows[0].values, (std::vector<double>{1, 2, 3}));
}

}  // namespace
}  // namespace tooluse::apps

namespace tooluse::apps {
namespace {

TEST(CheckMotorValues, NumbersGetTheMessagesOfTheTextReader) {
  const std::vector<double> good(12, 0.25);
  EXPECT_NO_THROW(check_motor_values(good, "m", 12));
  auto message = [](const std::vector<double>& v) {
    try {
      check_motor_values(v, "M[7]", 12);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(std::vector<double>(11, 0.0)), "M[7]: expected 12 motor values, found 11");
  std::vector<double> nan = good;
  nan[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(nan),
            "M[7]: value 3 'nan' is not finite (NaN and infinity are not motor values)");
  std::vector<double> inf = good;
  inf[11] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(inf),
            "M[7]: value 12 '-inf' is not finite (NaN and infinity are not motor values)");
}

}  // namespace
}  // namespace tooluse::apps
