#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracepick/apps/tracepick/statistics.h"
#include "tracepick/diagrams/pick_trial_record.h"

namespace tracepick::apps {

/// Two policies run on the same trials (same seed: the same bins, touches and noise), compared
/// pair by pair. A paired test sees a difference that the two runs' separate Wilson intervals
/// hide: most trials succeed (or fail) under both, and only the trials where exactly one policy
/// succeeded carry information about which is better.
struct PolicyComparison {
  std::string a;  ///< policy names
  std::string b;
  std::int64_t paired_trials{0};  ///< trials present in both runs
  std::int64_t both_succeeded{0};
  std::int64_t only_a{0};  ///< a succeeded, b failed
  std::int64_t only_b{0};
  std::int64_t both_failed{0};
  double difference{0.0};  ///< success rate of a minus b over the paired trials
  Interval difference_ci95{-1.0, 1.0};  ///< PairedDifferenceInterval
  double p_value{1.0};                  ///< McNemarExactP(only_a, only_b)
  /// Whether a is better than b at the 5 % level (p < 0.05 and a ahead).
  bool a_better() const { return p_value < 0.05 && only_a > only_b; }
};

/// Pairs `a_records` and `b_records` by trial index. Throws std::invalid_argument when a trial
/// index appears twice in a run, when a paired trial's seeds differ (not the same trials: runs
/// with other base seeds), or when no trial is in both.
PolicyComparison ComparePolicies(const std::string& a, const std::vector<diagrams::PickTrialRecord>& a_records,
                                 const std::string& b, const std::vector<diagrams::PickTrialRecord>& b_records);

/// comparison.json of a multi-policy `tracepick simulate`: an array of objects with the fields
/// above (a, b, paired_trials, both_succeeded, only_a, only_b, both_failed, difference,
/// difference_ci95 [lo, hi], p_value, a_better).
std::string ComparisonsToJson(const std::vector<PolicyComparison>& comparisons);

/// One line for the terminal: "fcn vs analytic: +1.2 points [0.3, 2.1] over 1000 paired trials
/// (18 only fcn, 6 only analytic), McNemar p = 0.023".
std::string ComparisonLine(const PolicyComparison& comparison);

}  // namespace tracepick::apps
