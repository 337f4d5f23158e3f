#include "tracepick/apps/tracepick/policy_comparison.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::apps {
namespace {

using diagrams::PickTrialRecord;

// Trials 0.. of base seed 3 with the given outcomes ('1' success, '0' failure).
std::vector<PickTrialRecord> Trials(const std::string& outcomes, std::uint64_t base_seed = 3) {
  std::vector<PickTrialRecord> records;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    PickTrialRecord r;
    r.trial = static_cast<std::int64_t>(i);
    r.seed = DeriveSeed(base_seed, i);
    r.success = outcomes[i] == '1';
    r.cause = r.success ? "ok" : "no_seal";
    records.push_back(r);
  }
  return records;
}

TEST(PolicyComparisonTest, CountsThePairsAndTestsOnlyTheDiscordantOnes) {
  // 20 trials: 12 both, 5 only fcn, 1 only pen, 2 neither.
  const std::string fcn = "11111111111111111000", pen = "11111111111100000100";
  const PolicyComparison c = ComparePolicies("fcn", Trials(fcn), "pen", Trials(pen));
  EXPECT_EQ(c.a, "fcn");
  EXPECT_EQ(c.b, "pen");
  EXPECT_EQ(c.paired_trials, 20);
  EXPECT_EQ(c.both_succeeded, 12);
  EXPECT_EQ(c.only_a, 5);
  EXPECT_EQ(c.only_b, 1);
  EXPECT_EQ(c.both_failed, 2);
  EXPECT_DOUBLE_EQ(c.difference, 4.0 / 20.0);
  EXPECT_NEAR(c.p_value, 2.0 * 7.0 / 64.0, 1e-12);  // 2 P(X <= 1), X ~ Bin(6, 1/2)
  EXPECT_FALSE(c.a_better());                         // 0.22: not at the 5 % level
  EXPECT_LT(c.difference_ci95.lo, c.difference);
  EXPECT_GT(c.difference_ci95.hi, c.difference);
  // Swapped, everything mirrors.
  const PolicyComparison swapped = ComparePolicies("pen", Trials(pen), "fcn", Trials(fcn));
  EXPECT_EQ(swapped.only_a, 1);
  EXPECT_EQ(swapped.only_b, 5);
  EXPECT_DOUBLE_EQ(swapped.difference, -c.difference);
  EXPECT_DOUBLE_EQ(swapped.p_value, c.p_value);
}

TEST(PolicyComparisonTest, ManyDiscordantTrialsOneWayAreAMeasuredDifference) {
  std::string a(200, '1'), b(200, '1');
  for (int i = 0; i < 12; ++i) b[static_cast<size_t>(i)] = '0';  // 12 only a, none only b
  const PolicyComparison c = ComparePolicies("fcn", Trials(a), "analytic", Trials(b));
  EXPECT_NEAR(c.p_value, 2.0 * std::pow(0.5, 12), 1e-15);
  EXPECT_TRUE(c.a_better());
  EXPECT_GT(c.difference_ci95.lo, 0.0);  // the interval excludes no difference
}

TEST(PolicyComparisonTest, PairsByTrialIndexAndSkipsTrialsInOneRunOnly) {
  std::vector<PickTrialRecord> a = Trials("1101"), b = Trials("10");  // b was cut short after 2 trials
  std::swap(a[0], a[3]);                                         // any order
  const PolicyComparison c = ComparePolicies("fcn", a, "pen", b);
  EXPECT_EQ(c.paired_trials, 2);
  EXPECT_EQ(c.both_succeeded, 1);
  EXPECT_EQ(c.only_a, 1);
}

TEST(PolicyComparisonTest, RunsOfOtherTrialsAreRefusedByName) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComparePolicies("fcn", Trials("11", 3), "pen", Trials("11", 4)), std::invalid_argument,
                                  "not the same trials");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComparePolicies("fcn", Trials("11"), "pen", {}), std::invalid_argument,
                                  "the fcn and pen runs have no trial in common");
  std::vector<PickTrialRecord> twice = Trials("11");
  twice[1] = twice[0];
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComparePolicies("fcn", twice, "pen", Trials("11")), std::invalid_argument,
                                  "trial 0 appears twice in the fcn run");
}

TEST(PolicyComparisonTest, WritesJsonAndALine) {
  const PolicyComparison c = ComparePolicies("fcn", Trials("1110"), "pen", Trials("1000"));
  const nlohmann::json j = nlohmann::json::parse(ComparisonsToJson({c}));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["a"], "fcn");
  EXPECT_EQ(j[0]["only_a"], 2);
  EXPECT_EQ(j[0]["only_b"], 0);
  EXPECT_EQ(j[0]["both_failed"], 1);
  EXPECT_DOUBLE_EQ(j[0]["p_value"].get<double>(), 0.5);
  EXPECT_EQ(j[0]["difference_ci95"].size(), 2u);
  EXPECT_FALSE(j[0]["a_better"].get<bool>());
  EXPECT_EQ(ComparisonLine(c).rfind("fcn vs pen: +50.0 points [", 0), 0u) << ComparisonLine(c);
  EXPECT_NE(ComparisonLine(c).find("(2 only fcn, 0 only pen), McNemar p = 0.5"), std::string::npos) << ComparisonLine(c);
}

}  // namespace
}  // namespace tracepick::apps
