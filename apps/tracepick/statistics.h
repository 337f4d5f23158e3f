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

/// Arithmetic mean; NaN for no values.
double Mean(const std::vector<double>& values);

/// Nearest-rank percentile (p in [0, 100]): the smallest value with at least p % of the values
/// at or below it, so the result is always one of the values. NaN for no values; throws
/// std::invalid_argument for p outside [0, 100].
double Percentile(std::vector<double> values, double p);

}  // namespace tracepick::apps
