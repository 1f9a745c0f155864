// PlotsHistory and changedLines (src/serve/plots_history.*): the plots of the last replies of
// POST /api/plots, by id, and a plot's changes as the lines that differ.
#include <string>

#include <gtest/gtest.h>

#include "slasim/serve/plots_history.hpp"

namespace slasim::serve {
namespace {

TEST(ChangedLines, TheLinesThatDifferByIndexOrNoneForAnotherCount) {
  const auto changed = changedLines("<svg>\na\nb\nc\n</svg>\n", "<svg>\na\nB\nc\n</svg>\n");
  ASSERT_TRUE(changed);
  ASSERT_EQ(changed->size(), 1u);
  EXPECT_EQ((*changed)[0].first, 2u);
  EXPECT_EQ((*changed)[0].second, "B");
  EXPECT_TRUE(changedLines("x\ny", "x\ny")->empty());
  EXPECT_EQ(changedLines("x\ny", "x\ny\n"), std::nullopt);  // a line more (an empty one) is another count
  EXPECT_EQ(changedLines("x\ny", "x"), std::nullopt);
  const auto last = changedLines("x\ny", "x\nz");
  ASSERT_TRUE(last && last->size() == 1u);
  EXPECT_EQ((*last)[0].first, 1u);
}

TEST(PlotsHistory, KeepsTheLastRepliesByIdAndForgetsTheOldest) {
  PlotsHistory history(2);
  const std::string a = history.keep({{"plot-camber", "one"}});
  const std::string b = history.keep({{"plot-camber", "two"}});
  EXPECT_NE(a, b);
  ASSERT_TRUE(history.find(a));
  EXPECT_EQ(history.find(a)->at(0).svg, "one");
  EXPECT_EQ(history.find(b)->at(0).svg, "two");
  const std::string c = history.keep({{"plot-camber", "three"}});
  EXPECT_EQ(history.find(a), nullptr);  // two kept: the oldest went
  EXPECT_EQ(history.find(c)->at(0).svg, "three");
  EXPECT_EQ(history.find("nothing"), nullptr);
  // Another server (a restart) gives other ids: a page that outlived the first never names one
  // of the second's replies.
  PlotsHistory restarted(2);
  EXPECT_NE(restarted.keep({{"plot-camber", "one"}}), a);
}

}  // namespace
}  // namespace slasim::serve
