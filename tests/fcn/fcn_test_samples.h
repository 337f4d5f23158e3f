#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "tracepick/perception/dataset/fcn_sample.h"

namespace tracepick::perception::testing {

/// The synthetic rule the training tests learn: a rough (noisy) depth surface with one flat
/// square of side `square` px somewhere; the target quality is 1 on a disc of radius 3 px at
/// the square's centre, 0 elsewhere ("best suction at the centre of the flattest patch").
/// suction_discs holds that disc, so the thesis criterion applies.
inline std::vector<FcnSample> FlatSquareSamples(int count, int size, int square, std::uint64_t seed,
                                                int channels = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> noise(0.0f, 1.0f);
  std::uniform_int_distribution<int> corner(1, size - square - 1);
  std::vector<FcnSample> samples;
  for (int n = 0; n < count; ++n) {
    FcnSample s;
    s.name = "flat_square_" + std::to_string(n);
    s.part = n % 2 ? "odd" : "even";
    s.input.resize(size, size);
    for (int i = 0; i < s.input.size(); ++i) s.input.data()[i] = 0.3f + 0.4f * noise(rng);
    const int u0 = corner(rng), v0 = corner(rng);
    s.input.block(v0, u0, square, square).setConstant(0.5f);
    const double cu = u0 + (square - 1) / 2.0, cv = v0 + (square - 1) / 2.0;
    FloatImage q = FloatImage::Zero(size, size);
    for (int v = 0; v < size; ++v) {
      for (int u = 0; u < size; ++u) {
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= 9.0) q(v, u) = 1.0f;
      }
    }
    s.targets.push_back(q);
    for (int c = 1; c < channels; ++c) s.targets.push_back(FloatImage::Constant(size, size, c == 2 ? 1.0f : 0.0f));
    s.suction_discs.emplace_back(cu, cv, 3.0);
    samples.push_back(std::move(s));
  }
  return samples;
}

}  // namespace tracepick::perception::testing
