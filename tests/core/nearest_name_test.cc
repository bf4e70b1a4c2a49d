#include "core/nearest_name.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace tooluse::core {
namespace {

TEST(EditDistance, CountsEachKindOfTypoAsOneEdit) {
  EXPECT_EQ(edit_distance("seed", "seed"), 0u);
  EXPECT_EQ(edit_distance("conditon", "condition"), 1u);  // a letter left out
  EXPECT_EQ(edit_distance("outt", "out"), 1u);            // one too many
  EXPECT_EQ(edit_distance("sped", "seed"), 1u);           // one wrong
  EXPECT_EQ(edit_distance("trails", "trials"), 1u);       // two swapped
  EXPECT_EQ(edit_distance("module_choise", "module_choice"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(NearestName, SuggestsALikelyTypoOnly) {
  const std::vector<std::string> names = {"--condition", "--conditions", "--seed", "--seed-base",
                                          "--out",       "--help",       "-h"};
  EXPECT_EQ(nearest_name("--conditon", names), "--condition");
  EXPECT_EQ(nearest_name("--conditons", names), "--conditions");
  EXPECT_EQ(nearest_name("--sede", names), "--seed");
  EXPECT_EQ(nearest_name("-seed", names), "--seed") << "the dashes do not count";
  EXPECT_EQ(nearest_name("--seed-bas", names), "--seed-base");
  EXPECT_EQ(nearest_name("--outt", names), "--out");
  EXPECT_EQ(nearest_name("--frobnicate", names), "");
  EXPECT_EQ(nearest_name("-x", names), "") << "one letter: any one-letter name is one edit away";
  EXPECT_EQ(nearest_name("--ot", names), "");
  EXPECT_EQ(nearest_name("--", names), "");
  EXPECT_EQ(nearest_name("--x", std::vector<std::string>{}), "");
}

TEST(NearestName, KeysOfAFile) {
  const std::vector<std::string> keys = {"goals", "module_choice", "epsilon", "learning", "dt"};
  EXPECT_EQ(did_you_mean("module_choise", keys), " (did you mean 'module_choice'?)");
  EXPECT_EQ(did_you_mean("lerning", keys), " (did you mean 'learning'?)");
  EXPECT_EQ(did_you_mean("dtt", keys), " (did you mean 'dt'?)");
  EXPECT_EQ(did_you_mean("colour", keys), "");  // another word, not a slip
}

}  // namespace
}  // namespace tooluse::core
