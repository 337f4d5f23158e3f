#pragma once

// Internal to perception/fcn: includes torch. Not for users (see fcn_model.h).

#include <vector>

#include <torch/torch.h>

#include "tracepick/perception/fcn/fcn_architecture.h"
#include "tracepick/perception/float_image.h"

namespace tracepick::perception::internal {

/// The architecture's layers as a torch module: conv0..convN-1 and the output conv "head".
class FcnModuleImpl : public torch::nn::Module {
 public:
  FcnModuleImpl(const FcnArchitecture& architecture, int output_channels);
  /// x: [N, 1, H, W] -> [N, output_channels, H, W].
  torch::Tensor forward(torch::Tensor x);

 private:
  std::vector<FcnLayerSpec> layers_;
  std::vector<torch::nn::Conv2d> convs_;
  torch::nn::Conv2d head_{nullptr};
};
TORCH_MODULE(FcnModule);

struct FcnModelImpl {
  FcnModule module{nullptr};     ///< float32: trained, saved, loaded
  FcnModule inference{nullptr};  ///< bfloat16 copy of `module` for Forward, or null (float32)

  /// Rebuilds `inference` from `module`'s weights when it exists (after training or loading).
  void RefreshInferenceCopy();
};

/// Xavier-uniform weights (gain 1) and zero biases from a generator seeded with `seed`.
void InitializeXavier(FcnModule& module, std::uint64_t seed);
/// Moves 4-D parameters to channels-last (oneDNN's fast layout here, DESIGN.md).
void ToChannelsLast(FcnModule& module);

/// [N, 1, H, W] float tensor (channels-last) from same-size images (checked by the caller).
torch::Tensor ImagesToTensor(const std::vector<FloatImage>& images);
/// Same-size images from the channel planes of an [N, C, H, W] tensor: out[n][c].
std::vector<std::vector<FloatImage>> TensorToImages(const torch::Tensor& tensor);

}  // namespace tracepick::perception::internal
