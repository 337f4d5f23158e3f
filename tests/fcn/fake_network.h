#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tracepick/perception/fcn/fcn_network.h"

namespace tracepick::perception::testing {

/// A network whose outputs are a fixed function of the input: post-processing, predictor and
/// block tests need known maps, not torch.
class FakeNetwork final : public FcnNetwork {
 public:
  using Function = std::function<std::vector<FloatImage>(const FloatImage&)>;
  FakeNetwork(int channels, Function function) : channels_(channels), function_(std::move(function)) {}

  int output_channels() const override { return channels_; }
  std::string Describe() const override { return "FakeNetwork"; }
  std::vector<std::vector<FloatImage>> Forward(const std::vector<FloatImage>& inputs) const override {
    CheckFcnInputs(inputs, Describe());
    std::vector<std::vector<FloatImage>> out;
    for (const FloatImage& input : inputs) out.push_back(function_(input));
    return out;
  }
  using FcnNetwork::Forward;

 private:
  int channels_;
  Function function_;
};

/// A quality map of size x size with a Gaussian bump of height `peak` at (u, v).
inline FloatImage Bump(int size, double u, double v, double sigma = 2.0, float peak = 1.0f) {
  FloatImage map(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      map(y, x) = peak * static_cast<float>(std::exp(-((x - u) * (x - u) + (y - v) * (y - v)) / (2 * sigma * sigma)));
  return map;
}

}  // namespace tracepick::perception::testing
