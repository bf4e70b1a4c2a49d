#include "apps/nearest_name.h"

#include <gtest/gtest.h>

namespace tooluse::apps {
namespace {

TEST(EditDistance, CountsEachKindOfTypoAsOneEdit) {
  EXPECT_EQ(edit_distance("seed", "seed"), 0);
  EXPECT_EQ(edit_distance("conditon", "condition"), 1);  // a letter left out
  EXPECT_EQ(edit_distance("outt", "out"), 1);            // one too many
  EXPECT_EQ(edit_distance("sped", "seed"), 1);           // one wrong
  EXPECT_EQ(edit_distance("trails", "trials"), 1);       // two swapped
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("abc", ""), 3);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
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
  EXPECT_EQ(nearest_name("--x", {}), "");
}

}  // namespace
}  // namespace tooluse::apps
