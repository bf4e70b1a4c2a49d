#include "apps/motor_csv.h"

#include <gtest/gtest.h>

#include <sstream>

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

TEST(MotorCsv, SeventeenDigitsRoundTrip) {
  for (double v : {0.1, -1.1742640687119286, 1e-300, 123456789.123456789}) {
    EXPECT_EQ(std::stod(format_number(v)), v);
  }
  EXPECT_EQ(format_number(0.1), "0.10000000000000001");
}

}  // namespace
}  // namespace tooluse::apps
