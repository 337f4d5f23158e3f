#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// Outputs on "y" a vector of independent random samples, drawn anew every `sample_period`
/// seconds (at k * sample_period) and held in between, like a ZeroOrderHold of noise (sensor
/// noise, disturbances). The output depends on the state only.
///
/// All randomness lives in the context: the engine is abstract state (a RandomGenerator) and
/// the held sample is discrete state. A default context is seeded with the constructor's
/// `default_seed`, so it is deterministic; System::SetRandomContext reseeds it from the trial's
/// generator. Either way the first sample is drawn when the state is set, so the output at t = 0
/// is already random. The Simulator's periodic update at t draws the sample that holds after t.
class RandomSource final : public LeafSystem {
 public:
  /// Uniform on [min, max).
  struct Uniform {
    double min{0.0};
    double max{1.0};
  };
  /// Normal with the given mean and standard deviation.
  struct Gaussian {
    double mean{0.0};
    double stddev{1.0};
  };
  enum class Distribution { kUniform, kGaussian };

  static constexpr std::uint64_t kDefaultSeed = RandomGenerator::kDefaultSeed;

  /// Throws std::logic_error if size < 1, the period is not positive and finite, a bound or
  /// max - min is not finite, or !(min < max).
  RandomSource(int size, Uniform distribution, double sample_period, std::uint64_t default_seed = kDefaultSeed);
  /// Throws std::logic_error if size < 1, the period is not positive and finite, the mean is
  /// not finite, or the standard deviation is negative or not finite.
  RandomSource(int size, Gaussian distribution, double sample_period, std::uint64_t default_seed = kDefaultSeed);

  int size() const { return size_; }
  double sample_period() const { return sample_period_; }
  Distribution distribution() const { return distribution_; }
  std::uint64_t default_seed() const { return default_seed_; }

 private:
  /// Seeds the engine with `default_seed` and draws the first sample.
  void SetDefaultState(const Context& context, State* state) const override;
  /// Seeds the engine with one 64-bit draw from `generator` and draws the first sample.
  void SetRandomState(const Context& context, State* state, RandomGenerator* generator) const override;
  RandomSource(int size, Distribution distribution, double a, double b, double sample_period,
               std::uint64_t default_seed);
  void Seed(std::uint64_t seed, State* state) const;
  /// Draws the next sample from the engine in `state` into its discrete state.
  void Draw(State* state) const;
  void Update(const Context& context, State* next) const;

  int size_;
  Distribution distribution_;
  double a_;  // min or mean
  double b_;  // max or stddev
  double sample_period_;
  std::uint64_t default_seed_;
};

}  // namespace tracepick::systems
