#include "tracepick/apps/tracepick/statistics.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace tracepick::apps {
namespace {

// Reference values: Newcombe, "Two-sided confidence intervals for the single proportion"
// (Stat. Med. 1998), method 3, and the usual 8/10 textbook example.
TEST(StatisticsTest, WilsonIntervalMatchesPublishedValues) {
  const Interval eight = WilsonInterval(8, 10);
  EXPECT_NEAR(eight.lo, 0.4902, 1e-4);
  EXPECT_NEAR(eight.hi, 0.9433, 1e-4);
  const Interval none = WilsonInterval(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  const Interval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);
  EXPECT_EQ(all.hi, 1.0);
  const Interval half = WilsonInterval(500, 1000);
  EXPECT_NEAR(half.lo, 0.4691, 1e-4);
  EXPECT_NEAR(half.hi, 0.5309, 1e-4);
}

TEST(StatisticsTest, WilsonIntervalIsSymmetricAndNarrowsWithMoreTrials) {
  const Interval a = WilsonInterval(3, 20), b = WilsonInterval(17, 20);
  EXPECT_NEAR(a.lo, 1.0 - b.hi, 1e-12);
  EXPECT_NEAR(a.hi, 1.0 - b.lo, 1e-12);
  const Interval wide = WilsonInterval(8, 10), narrow = WilsonInterval(800, 1000);
  EXPECT_LT(narrow.hi - narrow.lo, wide.hi - wide.lo);
  EXPECT_LT(narrow.lo, 0.8);
  EXPECT_GT(narrow.hi, 0.8);
  // A larger z (99 %) gives a wider interval.
  const Interval wider = WilsonInterval(8, 10, 2.5758293035489);
  EXPECT_LT(wider.lo, wide.lo);
  EXPECT_GT(wider.hi, wide.hi);
}

TEST(StatisticsTest, WilsonIntervalEdgeCasesAndErrors) {
  const Interval empty = WilsonInterval(0, 0);
  EXPECT_EQ(empty.lo, 0.0);
  EXPECT_EQ(empty.hi, 1.0);
  EXPECT_THROW(WilsonInterval(11, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(-1, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(1, 10, 0.0), std::invalid_argument);
}

// Exact binomial tails, by hand: 2 x 0.5^10; 2 x 21700 / 2^20 (k <= 5 of 20); an even split.
TEST(StatisticsTest, McNemarExactPMatchesTheBinomialTail) {
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
  EXPECT_NEAR(McNemarExactP(10, 0), 0.001953125, 1e-12);
  EXPECT_NEAR(McNemarExactP(0, 10), 0.001953125, 1e-12);
  EXPECT_NEAR(McNemarExactP(15, 5), 0.0413894653, 1e-9);
  EXPECT_DOUBLE_EQ(McNemarExactP(5, 5), 1.0);
  // Thousands of discordant pairs (log-space sums): close to the normal approximation's 0.32.
  EXPECT_NEAR(McNemarExactP(5000, 5100), 0.3245815, 1e-5);
  EXPECT_THROW(McNemarExactP(-1, 3), std::invalid_argument);
}

TEST(StatisticsTest, PairedDifferenceIntervalIsTheAgrestiMinInterval) {
  // b 15, c 5 of 100: (15.5 - 5.5) / 102 = 0.098 +- 1.96 sqrt((21 / 102 - 0.098^2) / 102).
  const Interval d = PairedDifferenceInterval(15, 5, 100);
  EXPECT_NEAR(d.lo, 0.0120635, 1e-6);
  EXPECT_NEAR(d.hi, 0.1840149, 1e-6);
  const Interval even = PairedDifferenceInterval(7, 7, 50);
  EXPECT_NEAR(even.lo, -even.hi, 1e-12);
  const Interval more = PairedDifferenceInterval(70, 70, 500);
  EXPECT_LT(more.hi, even.hi);  // narrower with more pairs
  const Interval all = PairedDifferenceInterval(3, 0, 3);
  EXPECT_LE(all.hi, 1.0);
  EXPECT_THROW(PairedDifferenceInterval(6, 5, 10), std::invalid_argument);  // more discordant than pairs
  EXPECT_THROW(PairedDifferenceInterval(1, 1, 0), std::invalid_argument);
  EXPECT_THROW(PairedDifferenceInterval(1, 1, 10, 0.0), std::invalid_argument);
}

TEST(StatisticsTest, MeanAndNearestRankPercentile) {
  std::vector<double> values;
  for (int i = 20; i >= 1; --i) values.push_back(i);  // unsorted on purpose
  EXPECT_DOUBLE_EQ(Mean(values), 10.5);
  EXPECT_EQ(Percentile(values, 95.0), 19.0);
  EXPECT_EQ(Percentile(values, 100.0), 20.0);
  EXPECT_EQ(Percentile(values, 0.0), 1.0);
  EXPECT_EQ(Percentile({1, 2, 3, 4}, 50.0), 2.0);
  EXPECT_EQ(Percentile({7}, 95.0), 7.0);
  EXPECT_TRUE(std::isnan(Mean({})));
  EXPECT_TRUE(std::isnan(Percentile({}, 95.0)));
  EXPECT_THROW(Percentile({1.0}, 101.0), std::invalid_argument);
}

}  // namespace
}  // namespace tracepick::apps
