#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tracepick/perception/fcn/fcn_network.h"

namespace tracepick::perception {

namespace internal {
struct TorchScriptModelImpl;  // torch::jit::Module (torchscript_model.cc)
}

/// A network trained in Python and exported with torch.jit.save (torch 1.13 or older format):
/// forward(x) with x a float [N, 1, H, W] tensor must return either one [N, C, H, W] tensor or a
/// tuple/list of [N, Ci, H, W] tensors (GG-CNN returns (pos, cos, sin, width)), which are
/// concatenated along the channel axis in their order. So a GG-CNN model's channels come out as
/// (quality, cos, sin, width): reorder in Python (or with `channel_order`) to tracepick's
/// (quality, sin 2 theta, cos 2 theta, width). Runs on the CPU under c10::InferenceMode;
/// Forward is thread-safe (the module is only read).
class TorchScriptModel final : public FcnNetwork {
 public:
  /// Loads `path` and runs one probe inference on a zero `probe_size` x `probe_size` input to
  /// learn the channel count and check that the output has the input's size. `channel_order`
  /// (empty = as returned) picks and orders the returned channels: out[c] = raw[order[c]].
  /// Throws std::runtime_error naming the file when it is missing, not a TorchScript archive,
  /// or its output has the wrong form, and for a bad channel_order.
  explicit TorchScriptModel(const std::string& path, int probe_size = 64, std::vector<int> channel_order = {});
  ~TorchScriptModel() override;

  const std::string& path() const { return path_; }
  int output_channels() const override { return channels_; }
  std::string Describe() const override { return "TorchScript model '" + path_ + "'"; }

  std::vector<std::vector<FloatImage>> Forward(const std::vector<FloatImage>& inputs) const override;
  using FcnNetwork::Forward;

 private:
  std::string path_;
  std::vector<int> channel_order_;
  int channels_{0};
  std::unique_ptr<internal::TorchScriptModelImpl> impl_;
};

}  // namespace tracepick::perception
