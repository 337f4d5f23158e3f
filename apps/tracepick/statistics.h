#pragma once

#include <cstdint>
#include <vector>

namespace tracepick::apps {

/// A closed interval [lo, hi].
struct Interval {
  double lo{0.0};
  double hi{1.0};
};

/// z of a two-sided 95 % normal interval.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson score interval for a binomial proportion (successes out of trials) at the confidence
/// given by `z`. Unlike the normal (Wald) interval it stays inside [0, 1] and is meaningful at
/// 0 or all successes and for small samples — what a Monte-Carlo success rate needs.
/// 0 trials gives [0, 1]. Throws std::invalid_argument unless 0 <= successes <= trials and z > 0.
Interval WilsonInterval(std::int64_t successes, std::int64_t trials, double z = kZ95);

/// Two-sided exact McNemar test of paired binary outcomes: the probability, were both equally
/// good, of a split of the b + c discordant pairs (b: only the first succeeded, c: only the
/// second) at least as uneven as this one — 2 P(X <= min(b, c)) for X ~ Binomial(b + c, 1/2),
/// at most 1. No discordant pair gives 1. Throws std::invalid_argument for negative counts.
double McNemarExactP(std::int64_t b, std::int64_t c);

/// Interval for the difference of two paired success rates, (b - c) / n over n pairs with b and
/// c discordant ones as above: the Agresti-Min adjusted Wald interval (0.5 added to each of the
/// four cells of the paired table), which keeps its coverage for small and lopsided counts.
/// Clamped to [-1, 1]. Throws std::invalid_argument unless 0 <= b + c <= n, n > 0 and z > 0.
Interval PairedDifferenceInterval(std::int64_t b, std::int64_t c, std::int64_t n, double z = kZ95);

/// Arithmetic mean; NaN for no values.
double Mean(const std::vector<double>& values);

/// Nearest-rank percentile (p in [0, 100]): the smallest value with at least p % of the values
/// at or below it, so the result is always one of the values. NaN for no values; throws
/// std::invalid_argument for p outside [0, 100].
double Percentile(std::vector<double> values, double p);

}  // namespace tracepick::apps
