#include "tracepick/perception/fcn/fcn_model.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "tracepick/perception/fcn/fcn_model_impl.h"

namespace tracepick::perception {
namespace internal {

using Kind = FcnLayerSpec::Kind;
namespace F = torch::nn::functional;

FcnModuleImpl::FcnModuleImpl(const FcnArchitecture& architecture, int output_channels)
    : layers_(architecture.layers) {
  architecture.Validate();
  int channels = 1;
  for (const FcnLayerSpec& layer : layers_) {
    if (layer.kind != Kind::kConv) continue;
    // "Same" padding for odd kernels: (k - 1) / 2 * dilation.
    auto options = torch::nn::Conv2dOptions(channels, layer.out_channels, layer.kernel)
                       .padding((layer.kernel / 2) * layer.dilation)
                       .dilation(layer.dilation);
    convs_.push_back(register_module("conv" + std::to_string(convs_.size()), torch::nn::Conv2d(options)));
    channels = layer.out_channels;
  }
  head_ = register_module("head", torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, output_channels, 1)));
}

torch::Tensor FcnModuleImpl::forward(torch::Tensor x) {
  std::vector<std::vector<int64_t>> sizes;  // input sizes of the open max pools
  std::size_t conv = 0;
  for (const FcnLayerSpec& layer : layers_) {
    switch (layer.kind) {
      case Kind::kConv:
        x = torch::relu(convs_[conv++]->forward(x));
        break;
      case Kind::kMaxPool:
        sizes.push_back({x.size(2), x.size(3)});
        x = F::max_pool2d(x, F::MaxPool2dFuncOptions(2).stride(2));
        break;
      case Kind::kUpsample: {
        // align_corners = true as GG-CNN2's nn.UpsamplingBilinear2d. In float32 always: this
        // libtorch's bfloat16 bilinear kernel is 2x slower (0.50 vs 0.24 ms at 78 -> 156 px), conversions included.
        const auto type = x.scalar_type();
        x = F::interpolate(x.to(torch::kFloat32), F::InterpolateFuncOptions()
                                                      .size(sizes.back())
                                                      .mode(torch::kBilinear)
                                                      .align_corners(true))
                .to(type);
        sizes.pop_back();
        break;
      }
    }
  }
  return head_->forward(x);
}

void InitializeXavier(FcnModule& module, std::uint64_t seed) {
  torch::NoGradGuard no_grad;
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  for (auto& item : module->named_parameters()) {
    torch::Tensor& p = item.value();
    if (p.dim() == 4) {
      const double receptive = static_cast<double>(p.size(2) * p.size(3));
      const double fan_in = static_cast<double>(p.size(1)) * receptive;
      const double fan_out = static_cast<double>(p.size(0)) * receptive;
      const double bound = std::sqrt(6.0 / (fan_in + fan_out));
      p.uniform_(-bound, bound, generator);
    } else {
      p.zero_();
    }
  }
}

void ToChannelsLast(FcnModule& module) {
  torch::NoGradGuard no_grad;
  for (auto& p : module->parameters()) {
    if (p.dim() == 4) p.set_data(p.contiguous(torch::MemoryFormat::ChannelsLast));
  }
}

void FcnModelImpl::RefreshInferenceCopy() {
  if (!inference) return;
  torch::NoGradGuard no_grad;
  auto source = module->parameters();
  auto target = inference->parameters();
  for (std::size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);  // converts to bfloat16
}

torch::Tensor ImagesToTensor(const std::vector<FloatImage>& images) {
  const int64_t n = static_cast<int64_t>(images.size());
  const int64_t h = images.front().rows();
  const int64_t w = images.front().cols();
  torch::Tensor tensor = torch::empty({n, 1, h, w}, torch::kFloat32);
  float* data = tensor.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i) {
    // FloatImage is row-major, the layout of one [H, W] plane.
    std::copy(images[i].data(), images[i].data() + h * w, data + i * h * w);
  }
  // With one channel, NCHW and NHWC have the same bytes: this only sets the strides.
  return tensor.contiguous(torch::MemoryFormat::ChannelsLast);
}

std::vector<std::vector<FloatImage>> TensorToImages(const torch::Tensor& tensor_in) {
  const torch::Tensor tensor = tensor_in.to(torch::kFloat32).contiguous();
  const int64_t n = tensor.size(0), c = tensor.size(1), h = tensor.size(2), w = tensor.size(3);
  const float* data = tensor.data_ptr<float>();
  std::vector<std::vector<FloatImage>> out(static_cast<std::size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    out[i].reserve(static_cast<std::size_t>(c));
    for (int64_t k = 0; k < c; ++k) {
      out[i].push_back(Eigen::Map<const FloatImage>(data + (i * c + k) * h * w, h, w));
    }
  }
  return out;
}

}  // namespace internal

FcnModel::FcnModel(const FcnArchitecture& architecture, FcnTask task, std::uint64_t seed)
    : architecture_(architecture), task_(task), impl_(std::make_unique<internal::FcnModelImpl>()) {
  impl_->module = internal::FcnModule(architecture_, output_channels());
  internal::InitializeXavier(impl_->module, seed);
  internal::ToChannelsLast(impl_->module);
  impl_->module->eval();
}

FcnModel::~FcnModel() = default;
FcnModel::FcnModel(FcnModel&&) noexcept = default;
FcnModel& FcnModel::operator=(FcnModel&&) noexcept = default;

std::string FcnModel::Describe() const {
  return "FcnModel " + architecture_.ToString() + " (" + FcnTaskName(task_) + ")";
}

std::int64_t FcnModel::ParameterCount() const {
  std::int64_t count = 0;
  for (const auto& p : impl_->module->parameters()) count += p.numel();
  return count;
}

std::vector<std::vector<FloatImage>> FcnModel::Forward(const std::vector<FloatImage>& inputs) const {
  CheckFcnInputs(inputs, Describe());
  c10::InferenceMode inference;
  // forward() is not const in torch; in eval mode it changes nothing (no batch norm, no dropout).
  if (impl_->inference) {
    const torch::Tensor input = internal::ImagesToTensor(inputs).to(torch::kBFloat16);
    return internal::TensorToImages(impl_->inference->forward(input));
  }
  torch::Tensor output = impl_->module->forward(internal::ImagesToTensor(inputs));
  return internal::TensorToImages(output);
}

void FcnModel::SaveWeights(const std::string& path) const {
  try {
    torch::serialize::OutputArchive archive;
    for (const auto& item : impl_->module->named_parameters()) {
      archive.write(item.key(), item.value().contiguous());
    }
    archive.save_to(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("FCN weights file '" + path + "': cannot write: " + e.what_without_backtrace());
  }
}

void FcnModel::LoadWeights(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("FCN weights file '" + path + "': no such file");
  }
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("FCN weights file '" + path + "': not a libtorch archive (corrupt or wrong format): " +
                             e.what_without_backtrace());
  }
  torch::NoGradGuard no_grad;
  for (auto& item : impl_->module->named_parameters()) {
    torch::Tensor value;
    try {
      archive.read(item.key(), value);
    } catch (const c10::Error& e) {
      throw std::runtime_error("FCN weights file '" + path + "': no tensor '" + item.key() + "' for " + Describe());
    }
    if (value.sizes() != item.value().sizes()) {
      throw std::runtime_error("FCN weights file '" + path + "': tensor '" + item.key() + "' has shape " +
                               c10::str(value.sizes()) + ", " + Describe() + " needs " +
                               c10::str(item.value().sizes()));
    }
    item.value().copy_(value);
  }
  impl_->RefreshInferenceCopy();
}

FcnModel FcnModel::Clone() const {
  FcnModel copy(architecture_, task_, 0);
  {
    torch::NoGradGuard no_grad;
    auto source = impl_->module->parameters();
    auto target = copy.impl_->module->parameters();
    for (std::size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
  }
  copy.SetInferencePrecision(precision_);
  return copy;
}

void FcnModel::SetInferencePrecision(FcnPrecision precision) {
  precision_ = ResolveFcnPrecision(precision);
  if (precision_ == FcnPrecision::kFloat32) {
    impl_->inference = nullptr;
    return;
  }
  impl_->inference = internal::FcnModule(architecture_, output_channels());
  impl_->inference->to(torch::kBFloat16);
  internal::ToChannelsLast(impl_->inference);
  impl_->inference->eval();
  impl_->RefreshInferenceCopy();
}

}  // namespace tracepick::perception
