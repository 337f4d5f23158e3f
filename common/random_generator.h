#pragma once

#include <cstdint>
#include <random>

namespace tracepick {

/// The one source of randomness: a seeded 64-bit Mersenne Twister. Systems draw from it only in
/// SetRandomState/SetRandomParameters (never from a member RNG), so a trial is a pure function
/// of its seed.
class RandomGenerator {
 public:
  using result_type = std::mt19937_64::result_type;

  static constexpr std::uint64_t kDefaultSeed = 5489u;

  RandomGenerator() : engine_(kDefaultSeed) {}
  explicit RandomGenerator(std::uint64_t seed) : engine_(seed) {}

  static constexpr result_type min() { return std::mt19937_64::min(); }
  static constexpr result_type max() { return std::mt19937_64::max(); }
  result_type operator()() { return engine_(); }

  /// Uniform in [0, 1).
  double Uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(engine_); }
  /// Standard normal.
  double Gaussian() { return std::normal_distribution<double>(0.0, 1.0)(engine_); }

  bool operator==(const RandomGenerator& other) const { return engine_ == other.engine_; }
  bool operator!=(const RandomGenerator& other) const { return !(*this == other); }

 private:
  std::mt19937_64 engine_;
};

/// A well-mixed seed for item `index` of a run with `base_seed` (SplitMix64 finalizer). Seeds of
/// neighbouring indices are statistically independent, so trial i depends on (base_seed, i) only.
std::uint64_t DeriveSeed(std::uint64_t base_seed, std::uint64_t index);

}  // namespace tracepick
