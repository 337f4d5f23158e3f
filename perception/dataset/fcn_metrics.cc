#include "tracepick/perception/dataset/fcn_metrics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tracepick/perception/labels/label_maps.h"

namespace tracepick::perception {
namespace {

void CheckSameSize(const FloatImage& a, const FloatImage& b, const char* name) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    std::ostringstream os;
    os << "DecodeGrasp: " << name << " map is " << b.cols() << " x " << b.rows()
       << " but the quality map is " << a.cols() << " x " << a.rows();
    throw std::invalid_argument(os.str());
  }
}

std::optional<double> Rate(int successes, int samples) {
  if (samples == 0) return std::nullopt;
  return static_cast<double>(successes) / samples;
}

nlohmann::ordered_json RateJson(const std::optional<double>& r) {
  return r ? nlohmann::ordered_json(*r) : nlohmann::ordered_json(nullptr);
}

std::string Percent(const std::optional<double>& r) {
  if (!r) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << 100.0 * *r << "%";
  return os.str();
}

}  // namespace

BestPixel FindBestPixel(const FloatImage& q) {
  if (q.size() == 0) throw std::invalid_argument("FindBestPixel: empty quality map");
  BestPixel best;
  bool first = true;
  for (Eigen::Index v = 0; v < q.rows(); ++v) {
    for (Eigen::Index u = 0; u < q.cols(); ++u) {
      const float x = q(v, u);
      if (!std::isfinite(x)) {
        std::ostringstream os;
        os << "FindBestPixel: quality " << x << " at pixel (" << u << ", " << v
           << ") is not finite";
        throw std::invalid_argument(os.str());
      }
      if (first || x > best.quality) {
        best.quality = x;
        best.uv = Eigen::Vector2d(static_cast<double>(u), static_cast<double>(v));
        first = false;
      }
    }
  }
  return best;
}

bool SuctionSuccess(const Eigen::Vector2d& uv, const std::vector<Eigen::Vector3d>& discs) {
  for (const auto& d : discs) {
    if ((uv - d.head<2>()).norm() <= d.z()) return true;
  }
  return false;
}

GraspPrediction DecodeGrasp(const FloatImage& quality, const FloatImage& sin2,
                            const FloatImage& cos2, const FloatImage* width,
                            const GraspDecodeConfig& config) {
  CheckSameSize(quality, sin2, "sin 2 theta");
  CheckSameSize(quality, cos2, "cos 2 theta");
  if (width) CheckSameSize(quality, *width, "width");
  if (!(std::isfinite(config.quality_smoothing_sigma_px) && config.quality_smoothing_sigma_px >= 0.0)) {
    std::ostringstream os;
    os << "DecodeGrasp: quality_smoothing_sigma_px = " << config.quality_smoothing_sigma_px
       << " must be finite and >= 0";
    throw std::invalid_argument(os.str());
  }
  BestPixel best;
  if (config.quality_smoothing_sigma_px > 0.0 && quality.size() > 0) {
    FindBestPixel(quality);  // the same checks on the raw map (finite values)
    FloatImage smooth(quality.rows(), quality.cols());
    const cv::Mat src(static_cast<int>(quality.rows()), static_cast<int>(quality.cols()),
                      CV_32FC1, const_cast<float*>(quality.data()));
    cv::Mat dst(src.rows, src.cols, CV_32FC1, smooth.data());
    cv::GaussianBlur(src, dst, cv::Size(0, 0), config.quality_smoothing_sigma_px, 0.0,
                     cv::BORDER_REFLECT);
    best = FindBestPixel(smooth);
    best.quality = quality(static_cast<int>(best.uv.y()), static_cast<int>(best.uv.x()));
  } else {
    best = FindBestPixel(quality);
  }
  const int u = static_cast<int>(best.uv.x()), v = static_cast<int>(best.uv.y());
  const double s = sin2(v, u), c = cos2(v, u);
  if (!std::isfinite(s) || !std::isfinite(c) || (width && !std::isfinite((*width)(v, u)))) {
    std::ostringstream os;
    os << "DecodeGrasp: angle/width maps are not finite at the best pixel (" << u << ", " << v
       << ")";
    throw std::invalid_argument(os.str());
  }
  GraspPrediction p;
  p.quality = best.quality;
  p.rect.center = best.uv;
  p.rect.theta = DecodeGraspAngle(s, c);
  p.rect.width = width ? std::max(0.0, static_cast<double>((*width)(v, u))) * config.max_width_px
                       : config.default_width_px;
  p.rect.height = config.jaw_height_px;
  return p;
}

GraspOutcome EvaluateGrasp(const GraspRectangle& predicted,
                           const std::vector<GraspRectangle>& labelled,
                           const GraspCriteria& criteria) {
  GraspOutcome o;
  for (const GraspRectangle& g : labelled) {
    if (RectangleContains(g, predicted.center)) o.position_success = true;
    if (predicted.AngleDifference(g) <= criteria.max_angle_difference_rad) {
      const double iou = predicted.IoU(g);
      o.best_iou = std::max(o.best_iou, iou);
      if (iou > criteria.min_iou) o.success = true;
    }
  }
  return o;
}

std::optional<double> FcnEvaluation::Counts::suction_success_rate() const {
  return Rate(suction_successes, suction_samples);
}
std::optional<double> FcnEvaluation::Counts::grasp_success_rate() const {
  return Rate(grasp_successes, grasp_samples);
}
std::optional<double> FcnEvaluation::Counts::grasp_position_success_rate() const {
  return Rate(grasp_position_successes, grasp_samples);
}

void FcnEvaluation::AddSuction(const std::string& part, bool success) {
  for (Counts* c : {&total_, &per_part_[part.empty() ? "(none)" : part]}) {
    ++c->suction_samples;
    c->suction_successes += success ? 1 : 0;
  }
}

void FcnEvaluation::AddGrasp(const std::string& part, const GraspOutcome& outcome) {
  for (Counts* c : {&total_, &per_part_[part.empty() ? "(none)" : part]}) {
    ++c->grasp_samples;
    c->grasp_successes += outcome.success ? 1 : 0;
    c->grasp_position_successes += outcome.position_success ? 1 : 0;
  }
}

std::string FcnEvaluation::ToJson() const {
  nlohmann::ordered_json j;
  j["samples"] = total_.samples();
  j["suction_samples"] = total_.suction_samples;
  j["grasp_samples"] = total_.grasp_samples;
  j["suction_success_rate"] = RateJson(total_.suction_success_rate());
  j["grasp_success_rate"] = RateJson(total_.grasp_success_rate());
  j["grasp_position_success_rate"] = RateJson(total_.grasp_position_success_rate());
  nlohmann::ordered_json parts = nlohmann::ordered_json::object();
  for (const auto& [name, c] : per_part_) {
    nlohmann::ordered_json p;
    p["samples"] = c.samples();
    p["suction_success_rate"] = RateJson(c.suction_success_rate());
    p["grasp_success_rate"] = RateJson(c.grasp_success_rate());
    p["grasp_position_success_rate"] = RateJson(c.grasp_position_success_rate());
    parts[name] = p;
  }
  j["per_part"] = parts;
  return j.dump(2);
}

std::string FcnEvaluation::ToTable() const {
  std::ostringstream os;
  auto row = [&](const std::string& name, const Counts& c) {
    os << std::left << std::setw(20) << name << std::right << std::setw(8) << c.samples()
       << std::setw(11) << Percent(c.suction_success_rate()) << std::setw(11)
       << Percent(c.grasp_success_rate()) << std::setw(11)
       << Percent(c.grasp_position_success_rate()) << "\n";
  };
  os << std::left << std::setw(20) << "part" << std::right << std::setw(8) << "samples"
     << std::setw(11) << "suction" << std::setw(11) << "grasp" << std::setw(11) << "position"
     << "\n";
  for (const auto& [name, c] : per_part_) row(name, c);
  row("total", total_);
  return os.str();
}

}  // namespace tracepick::perception
