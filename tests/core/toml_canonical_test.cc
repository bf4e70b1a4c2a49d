#include "core/toml_canonical.h"

#include <gtest/gtest.h>

#include "core/toml_reader.h"

namespace tooluse::core {
namespace {

std::string canonical(std::string_view text) {
  return canonical_toml(*TableReader::parse_text(text, "test.toml"));
}

TEST(CanonicalToml, OneSortedLineAValue) {
  EXPECT_EQ(canonical("b = 2\n[t]\ny = \"s\"\nx = [0.1, 2]\n[[rows]]\nk = true\n[[rows]]\nk = false\n"),
            "b = 2\nrows[0].k = true\nrows[1].k = false\nt.x = [0.1, 2]\nt.y = \"s\"\n");
}

TEST(CanonicalToml, SpellingCommentsAndOrderDoNotChangeIt) {
  const std::string a = canonical("[dmp]\ntau = 1.0\ndt = 0.04\n");
  EXPECT_EQ(a, canonical("# a comment\n[dmp]\n dt=4e-2   # again\ntau = 1\n"));
  EXPECT_EQ(a, canonical("dmp = { tau = 1, dt = 0.040 }\n"));
}

TEST(CanonicalToml, AnyValueAReaderSeesDifferentlyChangesIt) {
  const std::string a = canonical("[dmp]\ntau = 1.0\n");
  EXPECT_NE(a, canonical("[dmp]\ntau = 1.0000000000000002\n"));  // one ulp
  EXPECT_NE(a, canonical("[dmp]\ntau = \"1.0\"\n"));
  EXPECT_NE(a, canonical("[dmp]\ntau = [1.0]\n"));
  EXPECT_NE(canonical("s = \"a\\\"b\"\n"), canonical("s = \"a\\\\b\"\n"));
}

TEST(CanonicalToml, DifferencesNameTheKeys) {
  const std::string a = canonical("[dmp]\ntau = 1.0\nsteps = 50\n[arm]\nx = 1\n");
  const std::string b = canonical("[dmp]\ntau = 0.9\nsteps = 50\n[arm]\ny = 2\n");
  EXPECT_EQ(canonical_differences(a, a), std::vector<std::string>{});
  EXPECT_EQ(canonical_differences(a, b),
            (std::vector<std::string>{"arm.x: removed (was 1)", "arm.y: added (2)",
                                      "dmp.tau: was 1, now 0.9"}));
}

}  // namespace
}  // namespace tooluse::core
