#include "core/nearest_name.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace tooluse::core {
namespace {

TEST(NearestName, EditDistanceCountsSlipsOnce) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", "abc"), 0u);
  EXPECT_EQ(edit_distance("module_choise", "module_choice"), 1u);  // a substitution
  EXPECT_EQ(edit_distance("conditon", "condition"), 1u);           // a deletion
  EXPECT_EQ(edit_distance("intrest", "interest"), 1u);
  EXPECT_EQ(edit_distance("goasl", "goals"), 1u);                  // two neighbours swapped
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(NearestName, SuggestsOnlyANearName) {
  const std::vector<std::string> known = {"goals", "module_choice", "epsilon", "learning"};
  EXPECT_EQ(nearest_name("module_choise", known), "module_choice");
  EXPECT_EQ(nearest_name("lerning", known), "learning");
  EXPECT_EQ(nearest_name("colour", known), "");  // another word, not a slip
  EXPECT_EQ(nearest_name("", known), "");
  EXPECT_EQ(did_you_mean("epsilom", known), " (did you mean 'epsilon'?)");
  EXPECT_EQ(did_you_mean("zzz", known), "");
  // The first of two equally near names.
  EXPECT_EQ(nearest_name("ab", std::vector<std::string>{"ac", "ad"}), "ac");
}

}  // namespace
}  // namespace tooluse::core
