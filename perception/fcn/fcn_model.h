#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tracepick/perception/fcn/fcn_architecture.h"
#include "tracepick/perception/fcn/fcn_network.h"
#include "tracepick/perception/fcn/fcn_precision.h"

namespace tracepick::perception {

namespace internal {
struct FcnModelImpl;  // the torch::nn module (fcn_model_impl.h, torch inside)
}

/// The FCN of an FcnArchitecture for one task, in libtorch (CPU): ReLU after every hidden conv, a
/// linear 1 x 1 output conv (as GG-CNN's heads), Xavier-uniform weights and zero biases drawn
/// from its own generator seeded with `seed` (no global RNG, so two models built with one seed
/// are identical). Inference runs under c10::InferenceMode in channels-last layout, with the
/// process's libtorch thread count (SetTorchThreads), in float32 unless SetInferencePrecision says
/// otherwise. Forward is thread-safe; Train (FcnTrainer), LoadWeights and SetInferencePrecision
/// are not, and must not run while another thread calls Forward.
class FcnModel final : public FcnNetwork {
 public:
  FcnModel(const FcnArchitecture& architecture, FcnTask task, std::uint64_t seed = 0);
  ~FcnModel() override;
  FcnModel(FcnModel&&) noexcept;
  FcnModel& operator=(FcnModel&&) noexcept;

  const FcnArchitecture& architecture() const { return architecture_; }
  FcnTask task() const { return task_; }
  int output_channels() const override { return FcnOutputChannels(task_); }
  std::string Describe() const override;
  /// The number of trainable scalars (counted in the torch module).
  std::int64_t ParameterCount() const;

  std::vector<std::vector<FloatImage>> Forward(const std::vector<FloatImage>& inputs) const override;
  using FcnNetwork::Forward;

  /// Writes the weights (a libtorch archive). Throws std::runtime_error naming the path.
  void SaveWeights(const std::string& path) const;
  /// Reads weights saved by SaveWeights for the same architecture and task. Throws
  /// std::runtime_error naming the path when it is missing, corrupt or of another shape.
  void LoadWeights(const std::string& path);

  /// Runs Forward in `precision` (kAuto: what this CPU runs fastest, fcn_precision.h). bfloat16
  /// keeps a converted copy of the float32 weights, refreshed by LoadWeights and FcnTrainer.
  void SetInferencePrecision(FcnPrecision precision);
  /// kFloat32 or kBFloat16 (never kAuto).
  FcnPrecision inference_precision() const { return precision_; }

  /// A deep copy (weights and inference precision included).
  FcnModel Clone() const;

  /// For FcnTrainer.
  internal::FcnModelImpl& impl() { return *impl_; }
  const internal::FcnModelImpl& impl() const { return *impl_; }

 private:
  FcnArchitecture architecture_;
  FcnTask task_;
  FcnPrecision precision_{FcnPrecision::kFloat32};
  std::unique_ptr<internal::FcnModelImpl> impl_;
};

}  // namespace tracepick::perception
