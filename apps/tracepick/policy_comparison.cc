#include "tracepick/apps/tracepick/policy_comparison.h"

#include <cstdio>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tracepick::apps {
namespace {

std::map<std::int64_t, const diagrams::PickTrialRecord*> ByTrial(const std::string& policy,
                                                                 const std::vector<diagrams::PickTrialRecord>& records) {
  std::map<std::int64_t, const diagrams::PickTrialRecord*> by_trial;
  for (const diagrams::PickTrialRecord& r : records) {
    if (!by_trial.emplace(r.trial, &r).second) {
      throw std::invalid_argument("ComparePolicies: trial " + std::to_string(r.trial) + " appears twice in the " +
                                  policy + " run");
    }
  }
  return by_trial;
}

}  // namespace

PolicyComparison ComparePolicies(const std::string& a, const std::vector<diagrams::PickTrialRecord>& a_records,
                                 const std::string& b, const std::vector<diagrams::PickTrialRecord>& b_records) {
  const auto a_by_trial = ByTrial(a, a_records);
  const auto b_by_trial = ByTrial(b, b_records);
  PolicyComparison c;
  c.a = a;
  c.b = b;
  for (const auto& [trial, ra] : a_by_trial) {
    const auto it = b_by_trial.find(trial);
    if (it == b_by_trial.end()) continue;
    const diagrams::PickTrialRecord& rb = *it->second;
    if (ra->seed != rb.seed) {
      throw std::invalid_argument("ComparePolicies: trial " + std::to_string(trial) + " has seed " +
                                  std::to_string(ra->seed) + " in the " + a + " run but " + std::to_string(rb.seed) +
                                  " in the " + b + " run: not the same trials");
    }
    ++c.paired_trials;
    if (ra->success && rb.success) ++c.both_succeeded;
    else if (ra->success) ++c.only_a;
    else if (rb.success) ++c.only_b;
    else ++c.both_failed;
  }
  if (c.paired_trials == 0) {
    throw std::invalid_argument("ComparePolicies: the " + a + " and " + b + " runs have no trial in common");
  }
  c.difference = static_cast<double>(c.only_a - c.only_b) / static_cast<double>(c.paired_trials);
  c.difference_ci95 = PairedDifferenceInterval(c.only_a, c.only_b, c.paired_trials);
  c.p_value = McNemarExactP(c.only_a, c.only_b);
  return c;
}

std::string ComparisonsToJson(const std::vector<PolicyComparison>& comparisons) {
  nlohmann::json out = nlohmann::json::array();
  for (const PolicyComparison& c : comparisons) {
    out.push_back({{"a", c.a},
                   {"b", c.b},
                   {"paired_trials", c.paired_trials},
                   {"both_succeeded", c.both_succeeded},
                   {"only_a", c.only_a},
                   {"only_b", c.only_b},
                   {"both_failed", c.both_failed},
                   {"difference", c.difference},
                   {"difference_ci95", {c.difference_ci95.lo, c.difference_ci95.hi}},
                   {"p_value", c.p_value},
                   {"a_better", c.a_better()}});
  }
  return out.dump(2) + "\n";
}

std::string ComparisonLine(const PolicyComparison& c) {
  char text[320];
  std::snprintf(text, sizeof(text),
                "%s vs %s: %+.1f points [%+.1f, %+.1f] over %lld paired trials (%lld only %s, %lld only %s), "
                "McNemar p = %.3g",
                c.a.c_str(), c.b.c_str(), 100.0 * c.difference, 100.0 * c.difference_ci95.lo,
                100.0 * c.difference_ci95.hi, static_cast<long long>(c.paired_trials), static_cast<long long>(c.only_a),
                c.a.c_str(), static_cast<long long>(c.only_b), c.b.c_str(), c.p_value);
  return text;
}

}  // namespace tracepick::apps
