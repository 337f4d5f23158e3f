#include "tracepick/systems/primitives/random_source.h"

#include <cmath>
#include <string>

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {
namespace {

constexpr const char* kName = "RandomSource";

}  // namespace

RandomSource::RandomSource(int size, Uniform distribution, double sample_period, std::uint64_t default_seed)
    : RandomSource(size, Distribution::kUniform, distribution.min, distribution.max, sample_period, default_seed) {}

RandomSource::RandomSource(int size, Gaussian distribution, double sample_period, std::uint64_t default_seed)
    : RandomSource(size, Distribution::kGaussian, distribution.mean, distribution.stddev, sample_period,
                   default_seed) {}

RandomSource::RandomSource(int size, Distribution distribution, double a, double b, double sample_period,
                           std::uint64_t default_seed)
    : size_(size), distribution_(distribution), a_(a), b_(b), sample_period_(sample_period),
      default_seed_(default_seed) {
  internal::CheckPositiveSize(kName, "size", size);
  internal::CheckPeriod(kName, "the sample period", sample_period);
  if (distribution == Distribution::kUniform) {
    if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(b - a)) {
      internal::ThrowBadArgument(kName, "the uniform bounds must be finite, got min = " + internal::NumberText(a) +
                                            ", max = " + internal::NumberText(b));
    }
    if (!(a < b)) {
      internal::ThrowBadArgument(kName, "the uniform bounds need min < max, got min = " + internal::NumberText(a) +
                                            ", max = " + internal::NumberText(b));
    }
  } else {
    if (!std::isfinite(a)) {
      internal::ThrowBadArgument(kName, "the Gaussian mean must be finite, got " + internal::NumberText(a));
    }
    if (!(b >= 0.0) || !std::isfinite(b)) {
      internal::ThrowBadArgument(kName, "the Gaussian stddev must be finite and >= 0, got " + internal::NumberText(b));
    }
  }
  DeclareDiscreteState(size);
  DeclareAbstractState(RandomGenerator(default_seed));
  DeclareStateOutputPort("y", 0);
  DeclarePeriodicUnrestrictedUpdateEvent(sample_period, 0.0, &RandomSource::Update);
}

void RandomSource::SetDefaultState(const Context&, State* state) const { Seed(default_seed_, state); }

void RandomSource::SetRandomState(const Context&, State* state, RandomGenerator* generator) const {
  Seed((*generator)(), state);
}

void RandomSource::Seed(std::uint64_t seed, State* state) const {
  state->get_mutable_abstract_value<RandomGenerator>(0) = RandomGenerator(seed);
  Draw(state);
}

void RandomSource::Draw(State* state) const {
  RandomGenerator& engine = state->get_mutable_abstract_value<RandomGenerator>(0);
  Eigen::VectorXd& sample = state->get_mutable_discrete_value(0);
  for (Eigen::Index i = 0; i < sample.size(); ++i) {
    if (distribution_ == Distribution::kUniform) {
      double x = a_ + (b_ - a_) * engine.Uniform();
      if (!(x < b_)) x = std::nextafter(b_, a_);  // rounding can reach max; keep the interval half-open
      sample[i] = x;
    } else {
      sample[i] = a_ + b_ * engine.Gaussian();
    }
  }
}

void RandomSource::Update(const Context&, State* next) const { Draw(next); }

}  // namespace tracepick::systems
