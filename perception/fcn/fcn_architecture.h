#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracepick/perception/dataset/fcn_sample.h"

namespace tracepick::perception {

/// One layer of a fully convolutional network, as data.
struct FcnLayerSpec {
  enum class Kind {
    kConv,      ///< "same"-padded convolution (stride 1), followed by ReLU
    kMaxPool,   ///< 2 x 2 max pool, stride 2 (halves the size, rounding down)
    kUpsample,  ///< bilinear upsampling back to the size before the matching max pool
  };
  Kind kind{Kind::kConv};
  int out_channels{0};  ///< kConv only
  int kernel{0};        ///< kConv only, odd
  int dilation{1};      ///< kConv only

  bool operator==(const FcnLayerSpec& other) const {
    return kind == other.kind && out_channels == other.out_channels && kernel == other.kernel &&
           dilation == other.dilation;
  }
};

/// A fully convolutional network for FCN tasks: the hidden layers as data, then a 1 x 1 linear
/// output convolution with one channel per network output (FcnOutputChannels). Every kUpsample
/// restores the size of the input of the matching kMaxPool (a stack), so the output always has
/// the input's size, for any input size (not only multiples of 4).
///
/// Text form (for the CLI and model metadata), comma-separated layers:
///   "c<out>k<kernel>[d<dilation>]" conv, "p" max pool, "u" upsample; e.g. the default:
///   c16k11,c16k5,p,c16k5,c16k5,p,c32k5d2,c32k5d4,u,c16k3,u,c16k3
struct FcnArchitecture {
  std::vector<FcnLayerSpec> layers;

  /// The thesis's nine-layer network (fig. 3.12), which is GG-CNN2 (Morrison et al. 2020):
  /// 11x11/16 conv, 5x5/16 conv, pool, two 5x5/16 convs, pool, 5x5/32 convs dilated 2 and 4,
  /// two bilinear x2 upsamplings each followed by a 3x3/16 conv, and the 1x1 output layer.
  /// 66,625 parameters with one output channel (suction), 66,676 with four (grasp).
  static FcnArchitecture Default();
  /// A tiny net of the same shape (8 channels, small kernels) for tests.
  static FcnArchitecture Tiny();

  /// Parses the text form. Throws std::invalid_argument naming the layer text and what is wrong.
  static FcnArchitecture Parse(const std::string& text);
  std::string ToString() const;

  /// Throws std::invalid_argument unless the layers form a valid net: at least one conv,
  /// positive channels, odd kernels >= 1, dilation >= 1, every upsample matched by an earlier
  /// pool, and the last hidden layer a conv (so the output head sees ReLU features).
  void Validate() const;

  /// The number of weights and biases with `input_channels` and `output_channels`.
  std::int64_t ParameterCount(int input_channels, int output_channels) const;

  bool operator==(const FcnArchitecture& other) const { return layers == other.layers; }
};

/// Network output channels per task: suction {quality} = 1; grasp {quality, sin 2 theta,
/// cos 2 theta, width / max_width} = 4 (the FcnSample::targets order).
int FcnOutputChannels(FcnTask task);
/// "suction" / "grasp".
std::string FcnTaskName(FcnTask task);
/// Inverse of FcnTaskName; throws std::invalid_argument naming the text.
FcnTask ParseFcnTask(const std::string& text);
/// Channel names for reports: {"quality"} or {"quality", "sin2theta", "cos2theta", "width"}.
std::vector<std::string> FcnChannelNames(FcnTask task);

}  // namespace tracepick::perception
