#include "tracepick/perception/fcn/torchscript_model.h"

#include <filesystem>
#include <stdexcept>

#include <torch/script.h>

namespace tracepick::perception {
namespace internal {

struct TorchScriptModelImpl {
  // torch::jit::Module::forward is non-const; running it in eval mode under InferenceMode does
  // not change the module, so it is safe from several threads.
  mutable torch::jit::Module module;
};

namespace {

torch::Tensor ToTensor(const std::vector<FloatImage>& images) {
  const int64_t n = static_cast<int64_t>(images.size());
  const int64_t h = images.front().rows();
  const int64_t w = images.front().cols();
  torch::Tensor tensor = torch::empty({n, 1, h, w}, torch::kFloat32);
  float* data = tensor.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i) std::copy(images[i].data(), images[i].data() + h * w, data + i * h * w);
  return tensor;
}

// The output IValue as one [N, C, H, W] tensor, or an error text.
torch::Tensor Collect(const c10::IValue& output, const std::string& who) {
  std::vector<torch::Tensor> parts;
  if (output.isTensor()) {
    parts.push_back(output.toTensor());
  } else if (output.isTuple()) {
    for (const auto& element : output.toTupleRef().elements()) {
      if (!element.isTensor()) throw std::runtime_error(who + ": forward returned a tuple holding a non-tensor");
      parts.push_back(element.toTensor());
    }
  } else if (output.isTensorList()) {
    for (const auto& t : output.toTensorVector()) parts.push_back(t);
  } else {
    throw std::runtime_error(who + ": forward must return a tensor or a tuple/list of tensors, got " +
                             output.tagKind());
  }
  for (const auto& p : parts) {
    if (p.dim() != 4) {
      throw std::runtime_error(who + ": forward returned a tensor of shape " + c10::str(p.sizes()) +
                               ", expected [N, C, H, W]");
    }
  }
  return parts.size() == 1 ? parts.front() : torch::cat(parts, 1);
}

}  // namespace
}  // namespace internal

TorchScriptModel::TorchScriptModel(const std::string& path, int probe_size, std::vector<int> channel_order)
    : path_(path), channel_order_(std::move(channel_order)), impl_(std::make_unique<internal::TorchScriptModelImpl>()) {
  const std::string who = Describe();
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(who + ": no such file");
  try {
    impl_->module = torch::jit::load(path, torch::kCPU);
  } catch (const c10::Error& e) {
    throw std::runtime_error(who + ": not a TorchScript archive (torch.jit.save) or corrupt: " +
                             e.what_without_backtrace());
  }
  impl_->module.eval();
  if (probe_size < 4) throw std::runtime_error(who + ": probe size " + std::to_string(probe_size) + " < 4");
  torch::Tensor probe;
  try {
    c10::InferenceMode inference;
    probe = internal::Collect(impl_->module.forward({torch::zeros({1, 1, probe_size, probe_size})}), who);
  } catch (const c10::Error& e) {
    throw std::runtime_error(who + ": forward on a 1 x 1 x " + std::to_string(probe_size) + " x " +
                             std::to_string(probe_size) + " input failed: " + e.what_without_backtrace());
  }
  if (probe.size(2) != probe_size || probe.size(3) != probe_size) {
    throw std::runtime_error(who + ": output is " + std::to_string(probe.size(3)) + " x " +
                             std::to_string(probe.size(2)) + " px for a " + std::to_string(probe_size) +
                             " px input; an FCN must keep the input size");
  }
  const int raw_channels = static_cast<int>(probe.size(1));
  for (int c : channel_order_) {
    if (c < 0 || c >= raw_channels) {
      throw std::runtime_error(who + ": channel_order names channel " + std::to_string(c) + " but the model returns " +
                               std::to_string(raw_channels));
    }
  }
  channels_ = channel_order_.empty() ? raw_channels : static_cast<int>(channel_order_.size());
}

TorchScriptModel::~TorchScriptModel() = default;

std::vector<std::vector<FloatImage>> TorchScriptModel::Forward(const std::vector<FloatImage>& inputs) const {
  const std::string who = Describe();
  CheckFcnInputs(inputs, who);
  torch::Tensor output;
  try {
    c10::InferenceMode inference;
    output = internal::Collect(impl_->module.forward({internal::ToTensor(inputs)}), who);
    if (!channel_order_.empty()) {
      output = output.index_select(1, torch::tensor(std::vector<int64_t>(channel_order_.begin(), channel_order_.end())));
    }
    output = output.to(torch::kFloat32).contiguous();
  } catch (const c10::Error& e) {
    throw std::runtime_error(who + ": forward failed: " + e.what_without_backtrace());
  }
  const int64_t n = output.size(0), c = output.size(1), h = output.size(2), w = output.size(3);
  if (n != static_cast<int64_t>(inputs.size()) || h != inputs.front().rows() || w != inputs.front().cols()) {
    throw std::runtime_error(who + ": output shape " + c10::str(output.sizes()) + " does not match the input batch");
  }
  const float* data = output.data_ptr<float>();
  std::vector<std::vector<FloatImage>> out(static_cast<std::size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    for (int64_t k = 0; k < c; ++k) out[i].push_back(Eigen::Map<const FloatImage>(data + (i * c + k) * h * w, h, w));
  }
  return out;
}

}  // namespace tracepick::perception
