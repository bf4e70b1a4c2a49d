#include "core/toml_reader.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace tooluse::core {
namespace {

// Runs `f` and returns the InputError message (fails the test if none).
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

const char* kDoc = R"(top = 1
[t]
x = 1.5
n = 3
flag = true
name = "a"
pair = [1, 2.5]
rows = [[1, 2], [3, 4]]
ints = [1, 2, 3]
[t.sub]
y = -2
)";

struct Fixture : ::testing::Test {
  toml::table doc = toml::parse(std::string_view(kDoc), std::string_view("f.toml"));
  TableReader root{doc, "f.toml", ""};
};

TEST_F(Fixture, ReadsTypedValues) {
  TableReader t = root.table("t");
  EXPECT_EQ(t.number("x"), 1.5);
  EXPECT_EQ(t.number("n"), 3.0) << "an integer is accepted where a float is asked";
  EXPECT_EQ(t.integer("n"), 3);
  EXPECT_TRUE(t.boolean("flag"));
  EXPECT_EQ(t.string("name"), "a");
  EXPECT_EQ(t.numbers("pair", 2), (std::vector<double>{1, 2.5}));
  EXPECT_EQ(t.number_rows("rows", 2).size(), 2u);
  EXPECT_EQ(t.integers("ints").size(), 3u);
  EXPECT_EQ(t.table("sub").number("y"), -2);
}

// Integers with no exact double (beyond 2^53) are numbers too: rounded to
// the nearest double, as a float literal would be, not an internal error
// (toml++'s value<double>() is empty for them; found by the style_toml fuzz
// target, 2026-12-18).
TEST(TableReader, IntegersBeyondTheDoublesExactRangeAreNumbers) {
  const char* doc_text = R"(big = -500000000000000062
list = [-500000000000000062, 9007199254740993, 1.5]
rows = [[9007199254740993, 2]]
)";
  toml::table doc = toml::parse(std::string_view(doc_text), std::string_view("b.toml"));
  TableReader t{doc, "b.toml", ""};
  EXPECT_EQ(t.number("big"), -500000000000000064.0);
  EXPECT_EQ(t.numbers("list", 3), (std::vector<double>{-500000000000000064.0, 9007199254740992.0, 1.5}));
  EXPECT_EQ(t.number_rows("rows", 2), (std::vector<std::vector<double>>{{9007199254740992.0, 2}}));
}

TEST_F(Fixture, MissingKeyNamesTheTableAndItsLine) {
  TableReader t = root.table("t");
  EXPECT_EQ(error_of([&] { t.number("absent"); }), "f.toml:2: [t]: missing key 'absent'");
}

TEST_F(Fixture, WrongTypeNamesFileLineAndKey) {
  TableReader t = root.table("t");
  EXPECT_EQ(error_of([&] { t.number("name"); }),
            "f.toml:6: t.name: expected a number, found a string");
  EXPECT_EQ(error_of([&] { t.integer("x"); }), "f.toml:3: t.x: expected an integer, found a float");
  EXPECT_EQ(error_of([&] { t.numbers("pair", 3); }),
            "f.toml:7: t.pair: expected 3 numbers, found 2");
}

TEST_F(Fixture, ConstraintsAreChecked) {
  TableReader t = root.table("t");
  TableReader sub = t.table("sub");
  EXPECT_EQ(error_of([&] { sub.positive("y"); }), "f.toml:11: t.sub.y: must be > 0, got -2");
  EXPECT_EQ(error_of([&] { t.integer_in("n", 0, 2); }), "f.toml:4: t.n: must be in 0..2, got 3");
}

TEST_F(Fixture, UnreadKeysAreUnknown) {
  TableReader t = root.table("t");
  t.number("x");
  std::string e = error_of([&] { t.finish(); });
  EXPECT_NE(e.find("f.toml:4: t.n: unknown key"), std::string::npos) << e;
}

TEST(TableReader, UnknownKeysSuggestTheNearestKnownOne) {
  const char* doc = R"(colour = 1
[t]
rate = 1.5
numbr = 3
falg = true
)";
  toml::table parsed = toml::parse(std::string_view(doc), std::string_view("g.toml"));
  TableReader root(parsed, "g.toml", "");
  // finish(): among the keys read and those asked for with has().
  TableReader t = root.table("t");
  t.number("rate");
  t.boolean("falg");
  EXPECT_FALSE(t.has("number"));
  std::string e = error_of([&] { t.finish(); });
  EXPECT_NE(e.find("g.toml:4: t.numbr: unknown key (did you mean 'number'?)"), std::string::npos)
      << e;
  // expect_keys(): before anything is read, the first unknown key in file order.
  TableReader u = root.table("t");
  e = error_of([&] { u.expect_keys({"rate", "number", "flag"}); });
  EXPECT_NE(e.find("g.toml:4: t.numbr: unknown key (did you mean 'number'?)"), std::string::npos)
      << e;
  TableReader v = root.table("t");
  v.expect_keys({"rate", "numbr", "falg"});
  // Another word: no suggestion.
  e = error_of([&] { root.expect_keys({"t", "color_scheme"}); });
  EXPECT_NE(e.find("g.toml:1: colour: unknown key"), std::string::npos) << e;
  EXPECT_EQ(e.find("did you mean"), std::string::npos) << e;
}

TEST(TableReader, SyntaxErrorsCarryTheLine) {
  std::string path = testing::TempDir() + "/bad_syntax.toml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("[a]\nx = 1\ny = = 2\n", f);
    std::fclose(f);
  }
  std::string e = error_of([&] { TableReader::parse_file(path); });
  EXPECT_EQ(e.rfind(path + ":3: ", 0), 0u) << e;
}

}  // namespace
}  // namespace tooluse::core
