#include "tracepick/perception/fcn/fcn_predictor.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "tracepick/perception/fcn/fcn_model_file.h"
#include "tracepick/perception/fcn/fcn_postprocessing.h"
#include "tracepick/perception/fcn/network_pair_runner.h"

namespace tracepick::perception {

const char* FcnPredictionStatusName(FcnPredictionStatus status) {
  switch (status) {
    case FcnPredictionStatus::kOk:
      return "ok";
    case FcnPredictionStatus::kNoModel:
      return "no model";
    case FcnPredictionStatus::kRoiOutsideImage:
      return "ROI outside the image";
    case FcnPredictionStatus::kNoValidDepth:
      return "no valid depth in the crop";
  }
  return "?";
}

void FcnPredictorConfig::Validate() const {
  preprocess.Validate();
  auto check_sigma = [](double sigma, const char* name) {
    if (!std::isfinite(sigma) || sigma < 0.0) {
      throw std::invalid_argument(std::string("FcnPredictorConfig.") + name + ": " + std::to_string(sigma) +
                                  " is not finite and >= 0");
    }
  };
  check_sigma(quality_sigma_px, "quality_sigma_px");
  check_sigma(angle_sigma_px, "angle_sigma_px");
  check_sigma(width_sigma_px, "width_sigma_px");
  if (!std::isfinite(max_peak_distance_px) || max_peak_distance_px < 0.0) {
    throw std::invalid_argument("FcnPredictorConfig.max_peak_distance_px: " + std::to_string(max_peak_distance_px) +
                                " is not finite and >= 0");
  }
  if (peak_min_distance_px < 1) {
    throw std::invalid_argument("FcnPredictorConfig.peak_min_distance_px: " + std::to_string(peak_min_distance_px) +
                                " < 1");
  }
  if (!std::isfinite(peak_threshold)) throw std::invalid_argument("FcnPredictorConfig.peak_threshold: not finite");
  if (top_k < 1) throw std::invalid_argument("FcnPredictorConfig.top_k: " + std::to_string(top_k) + " < 1");
  if (!std::isfinite(grasp_max_width_px) || grasp_max_width_px <= 0.0) {
    throw std::invalid_argument("FcnPredictorConfig.grasp_max_width_px: " + std::to_string(grasp_max_width_px) +
                                " is not positive and finite");
  }
}

FcnPredictor::FcnPredictor(std::shared_ptr<const FcnNetwork> suction, std::shared_ptr<const FcnNetwork> grasp,
                           const FcnPredictorConfig& config)
    : suction_(std::move(suction)), grasp_(std::move(grasp)), config_(config) {
  config_.Validate();
  if (!suction_ && !grasp_) throw std::invalid_argument("FcnPredictor: neither a suction nor a grasp network");
  if (suction_ && suction_->output_channels() != 1) {
    throw std::invalid_argument("FcnPredictor: suction network " + suction_->Describe() + " has " +
                                std::to_string(suction_->output_channels()) + " output channels, expected 1");
  }
  if (grasp_ && grasp_->output_channels() != 3 && grasp_->output_channels() != 4) {
    throw std::invalid_argument("FcnPredictor: grasp network " + grasp_->Describe() + " has " +
                                std::to_string(grasp_->output_channels()) +
                                " output channels, expected 3 (quality, sin, cos) or 4 (+ width)");
  }
  if (config_.parallel_networks && suction_ && grasp_) runner_ = std::make_shared<NetworkPairRunner>();
}

FcnPredictor FcnPredictor::FromFiles(const std::string& suction_path, const std::string& grasp_path,
                                     FcnPredictorConfig config) {
  std::shared_ptr<const FcnNetwork> suction, grasp;
  std::optional<FcnModelMetadata> suction_meta;
  if (!suction_path.empty()) {
    LoadedFcnModel loaded = LoadFcnModel(suction_path, config.precision);
    loaded.metadata.CheckCompatible(FcnTask::kSuction, loaded.metadata.preprocess, suction_path);
    suction = loaded.network;
    suction_meta = loaded.metadata;
    config.preprocess = loaded.metadata.preprocess;
  }
  if (!grasp_path.empty()) {
    LoadedFcnModel loaded = LoadFcnModel(grasp_path, config.precision);
    if (suction_meta) {
      loaded.metadata.CheckCompatible(FcnTask::kGrasp, suction_meta->preprocess, grasp_path);
    } else {
      loaded.metadata.CheckCompatible(FcnTask::kGrasp, loaded.metadata.preprocess, grasp_path);
    }
    grasp = loaded.network;
    config.preprocess = loaded.metadata.preprocess;
    config.grasp_max_width_px = loaded.metadata.grasp_max_width_px;
  }
  return FcnPredictor(suction, grasp, config);
}

FcnPrediction FcnPredictor::Predict(const DepthImage& depth, const Eigen::Vector2d& roi_center) const {
  if (!roi_center.allFinite()) throw std::invalid_argument("FcnPredictor::Predict: the ROI centre is not finite");
  FcnPrediction prediction;
  const long u = std::lround(roi_center.x()), v = std::lround(roi_center.y());
  if (u < 0 || v < 0 || u >= depth.width() || v >= depth.height()) {
    prediction.status = FcnPredictionStatus::kRoiOutsideImage;
    prediction.message = "ROI centre (" + std::to_string(roi_center.x()) + ", " + std::to_string(roi_center.y()) +
                         ") is outside the " + std::to_string(depth.width()) + " x " +
                         std::to_string(depth.height()) + " image";
    return prediction;
  }
  const CropWindow window = CropWindow::CenteredAt(roi_center.x(), roi_center.y(), config_.preprocess.crop_size);
  FloatImage input;
  try {
    input = PreprocessDepth(depth, window, config_.preprocess);
  } catch (const std::runtime_error& e) {
    prediction.status = FcnPredictionStatus::kNoValidDepth;
    prediction.message = e.what();
    prediction.maps.window = window;
    return prediction;
  }
  return PredictCrop(input, window);
}

FcnPrediction FcnPredictor::PredictCrop(const FloatImage& input, const CropWindow& window) const {
  const int s = config_.preprocess.crop_size;
  if (input.rows() != s || input.cols() != s) {
    throw std::invalid_argument("FcnPredictor: input crop is " + std::to_string(input.cols()) + " x " +
                                std::to_string(input.rows()) + " px, the models expect " + std::to_string(s) + " x " +
                                std::to_string(s) + " (preprocess '" + config_.preprocess.ToString() + "')");
  }
  std::vector<FloatImage> suction_outputs, grasp_outputs;
  if (runner_) {
    runner_->Run(suction_.get(), grasp_.get(), input, &suction_outputs, &grasp_outputs);
  } else {
    // Two sequential calls cost within 10 % of any fused variant (DESIGN.md).
    if (suction_) suction_outputs = suction_->Forward(input);
    if (grasp_) grasp_outputs = grasp_->Forward(input);
  }
  return PostProcess(suction_ ? &suction_outputs : nullptr, grasp_ ? &grasp_outputs : nullptr, window);
}

FcnPrediction FcnPredictor::PostProcess(const std::vector<FloatImage>* suction_outputs,
                                        const std::vector<FloatImage>* grasp_outputs,
                                        const CropWindow& window) const {
  FcnPrediction prediction;
  prediction.maps.window = window;
  if (!suction_outputs && !grasp_outputs) return prediction;
  const FcnPredictorConfig& c = config_;
  auto full = [&window](const MapPeak& peak) { return window.ToFull(Eigen::Vector2d(peak.u, peak.v)); };
  // The peaks of a quality map, within max_peak_distance_px of the crop centre when set: the map
  // is lowered to its minimum outside that disc, so the best pixel inside is a peak.
  auto peaks = [&c](const FloatImage& q) {
    if (c.max_peak_distance_px <= 0.0) return FindLocalMaxima(q, c.peak_min_distance_px, -INFINITY, c.top_k);
    FloatImage masked = q;
    const float low = q.minCoeff();
    const double cu = 0.5 * (q.cols() - 1), cv = 0.5 * (q.rows() - 1), r2 = c.max_peak_distance_px * c.max_peak_distance_px;
    for (Eigen::Index v = 0; v < q.rows(); ++v) {
      for (Eigen::Index u = 0; u < q.cols(); ++u) {
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) > r2) masked(v, u) = low;
      }
    }
    std::vector<MapPeak> found = FindLocalMaxima(masked, c.peak_min_distance_px, -INFINITY, c.top_k);
    const auto outside = [&](const MapPeak& p) { return (p.u - cu) * (p.u - cu) + (p.v - cv) * (p.v - cv) > r2; };
    found.erase(std::remove_if(found.begin(), found.end(), outside), found.end());
    return found;
  };
  auto check_finite = [](const FloatImage& map, const char* what) {
    if (!map.allFinite()) throw std::runtime_error(std::string("FcnPredictor: the ") + what + " output is not finite");
  };
  if (suction_outputs) {
    if (suction_outputs->size() != 1) throw std::invalid_argument("FcnPredictor: suction outputs must be 1 channel");
    check_finite(suction_outputs->front(), "suction quality");
    prediction.maps.suction_quality = GaussianSmooth(suction_outputs->front(), c.quality_sigma_px);
    const FloatImage& q = prediction.maps.suction_quality;
    for (const MapPeak& peak : peaks(q)) {
      if (!prediction.top_k.suction.empty() && peak.value < c.peak_threshold) break;
      const Eigen::Vector2d uv = full(peak);
      prediction.top_k.suction.push_back({true, uv.x(), uv.y(), peak.value});
    }
    prediction.suction = prediction.top_k.suction.front();
  }
  if (grasp_outputs) {
    const std::size_t n = grasp_outputs->size();
    if (n != 3 && n != 4) throw std::invalid_argument("FcnPredictor: grasp outputs must be 3 or 4 channels");
    const auto& g = *grasp_outputs;
    for (std::size_t k = 0; k < n; ++k) check_finite(g[k], "grasp");
    prediction.maps.grasp_quality = GaussianSmooth(g[0], c.quality_sigma_px);
    const FloatImage sin2 = GaussianSmooth(g[1], c.angle_sigma_px);
    const FloatImage cos2 = GaussianSmooth(g[2], c.angle_sigma_px);
    FloatImage& angle = prediction.maps.grasp_angle;
    angle.resize(sin2.rows(), sin2.cols());
    for (Eigen::Index i = 0; i < angle.size(); ++i) {
      // atan2 in (-pi, pi] halves to (-pi/2, pi/2]; wrap pi/2 to -pi/2 as GraspRectangle does.
      double theta = 0.5 * std::atan2(static_cast<double>(sin2.data()[i]), static_cast<double>(cos2.data()[i]));
      if (theta >= M_PI / 2.0) theta -= M_PI;
      angle.data()[i] = static_cast<float>(theta);
    }
    if (n == 4) {
      prediction.maps.grasp_width_px =
          (GaussianSmooth(g[3], c.width_sigma_px).array() * static_cast<float>(c.grasp_max_width_px)).matrix();
    }
    const FloatImage& q = prediction.maps.grasp_quality;
    for (const MapPeak& peak : peaks(q)) {
      if (!prediction.top_k.grasp.empty() && peak.value < c.peak_threshold) break;
      const Eigen::Vector2d uv = full(peak);
      // The angle in double from the smoothed sin/cos (the float map can round below -pi/2).
      double theta = 0.5 * std::atan2(static_cast<double>(sin2(peak.v, peak.u)), static_cast<double>(cos2(peak.v, peak.u)));
      if (theta >= M_PI / 2.0) theta -= M_PI;
      GraspCandidate candidate{true, uv.x(), uv.y(), theta, 0.0, peak.value};
      if (n == 4) candidate.width_px = std::max(0.0f, prediction.maps.grasp_width_px(peak.v, peak.u));
      prediction.top_k.grasp.push_back(candidate);
    }
    prediction.grasp = prediction.top_k.grasp.front();
  }
  prediction.status = FcnPredictionStatus::kOk;
  return prediction;
}

}  // namespace tracepick::perception
