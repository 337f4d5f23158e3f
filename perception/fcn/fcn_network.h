#pragma once

#include <string>
#include <vector>

#include "tracepick/perception/float_image.h"

namespace tracepick::perception {

/// A network that maps a batch of single-channel S x S inputs (normalized depth crops) to
/// output_channels() images of the same size each: an FcnModel trained here or a TorchScript
/// module exported from Python. Forward is const and keeps no per-call state, so one network can
/// be shared by many predictors and threads.
class FcnNetwork {
 public:
  virtual ~FcnNetwork() = default;

  virtual int output_channels() const = 0;
  /// What it is, for messages ("FcnModel c16k11,... (grasp)", "TorchScript model 'x.pt'").
  virtual std::string Describe() const = 0;

  /// outputs[i][c] is channel c for inputs[i]. Throws std::invalid_argument (via
  /// CheckFcnInputs) for an empty batch, inputs of different sizes, a size below 4 x 4 or a
  /// value that is not finite, naming the sample and pixel.
  virtual std::vector<std::vector<FloatImage>> Forward(const std::vector<FloatImage>& inputs) const = 0;
  /// One input.
  std::vector<FloatImage> Forward(const FloatImage& input) const;
};

/// The input checks every FcnNetwork::Forward applies; `who` starts the message.
void CheckFcnInputs(const std::vector<FloatImage>& inputs, const std::string& who);

}  // namespace tracepick::perception
