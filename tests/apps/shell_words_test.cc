#include "apps/shell_words.h"

#include <gtest/gtest.h>

namespace tooluse::apps {
namespace {

TEST(ShellWords, SafeWordsStayBare) {
  EXPECT_EQ(shell_quote("sweeps/paper"), "sweeps/paper");
  EXPECT_EQ(shell_quote("--conditions=H1,H1-CL"), "--conditions=H1,H1-CL");
}

TEST(ShellWords, OthersAreSingleQuoted) {
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("my sweeps"), "'my sweeps'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
}

TEST(ShellWords, JoinQuotesEachWord) {
  EXPECT_EQ(shell_join({"tooluse", "sweep", "--out", "a b"}), "tooluse sweep --out 'a b'");
  EXPECT_EQ(shell_join({}), "");
}

}  // namespace
}  // namespace tooluse::apps
