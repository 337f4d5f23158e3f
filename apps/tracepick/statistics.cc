#include "tracepick/apps/tracepick/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tracepick::apps {

Interval WilsonInterval(std::int64_t successes, std::int64_t trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("WilsonInterval: need 0 <= successes <= trials, got " + std::to_string(successes) +
                                " successes out of " + std::to_string(trials));
  }
  if (!(z > 0.0) || !std::isfinite(z)) throw std::invalid_argument("WilsonInterval: z must be positive and finite");
  if (trials == 0) return {0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0 or all successes the bound is exactly 0 or 1; the formula gives it only up to round-off.
  return {successes == 0 ? 0.0 : std::max(0.0, center - half), successes == trials ? 1.0 : std::min(1.0, center + half)};
}

double McNemarExactP(std::int64_t b, std::int64_t c) {
  if (b < 0 || c < 0) {
    throw std::invalid_argument("McNemarExactP: discordant counts must be >= 0, got " + std::to_string(b) + " and " +
                                std::to_string(c));
  }
  const std::int64_t n = b + c;
  if (n == 0) return 1.0;
  const std::int64_t k_max = std::min(b, c);
  // P(X <= k_max) by summing binomial terms in log space (n may be many thousands).
  const double log_n_factorial_half_n = std::lgamma(static_cast<double>(n) + 1.0) + static_cast<double>(n) * std::log(0.5);
  double tail = 0.0;
  for (std::int64_t k = 0; k <= k_max; ++k) {
    tail += std::exp(log_n_factorial_half_n - std::lgamma(static_cast<double>(k) + 1.0) -
                     std::lgamma(static_cast<double>(n - k) + 1.0));
  }
  return std::min(1.0, 2.0 * tail);
}

Interval PairedDifferenceInterval(std::int64_t b, std::int64_t c, std::int64_t n, double z) {
  if (b < 0 || c < 0 || n <= 0 || b + c > n) {
    throw std::invalid_argument("PairedDifferenceInterval: need b, c >= 0, n > 0 and b + c <= n, got b " +
                                std::to_string(b) + ", c " + std::to_string(c) + ", n " + std::to_string(n));
  }
  if (!(z > 0.0) || !std::isfinite(z)) throw std::invalid_argument("PairedDifferenceInterval: z must be positive and finite");
  const double b1 = static_cast<double>(b) + 0.5, c1 = static_cast<double>(c) + 0.5, n1 = static_cast<double>(n) + 2.0;
  const double difference = (b1 - c1) / n1;
  const double half = z * std::sqrt(std::max(0.0, (b1 + c1) / n1 - difference * difference) / n1);
  return {std::max(-1.0, difference - half), std::min(1.0, difference + half)};
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double Percentile(std::vector<double> values, double p) {
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument("Percentile: p must be in [0, 100]");
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const size_t index = rank < 1.0 ? 0 : static_cast<size_t>(rank) - 1;
  return values[std::min(index, values.size() - 1)];
}

}  // namespace tracepick::apps
