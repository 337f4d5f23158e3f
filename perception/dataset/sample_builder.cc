#include "tracepick/perception/dataset/sample_builder.h"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace tracepick::perception {
namespace {

// A label is "in" the crop when its centre pixel is; discs and rectangles may stick out.
bool InCrop(const Eigen::Vector2d& uv, int size) {
  return uv.x() >= -0.5 && uv.y() >= -0.5 && uv.x() < size - 0.5 && uv.y() < size - 0.5;
}

Eigen::Vector2d LabelCenter(const LabelMeShape& s) {
  return s.points.size() == 1 ? s.points[0] : Eigen::Vector2d(0.5 * (s.points[0] + s.points[1]));
}

void FillTargets(FcnSample& sample, const LabelMeFile& labels, FcnTask task,
                 const CropWindow& window, const SampleBuilderConfig& config) {
  const int S = window.size;
  for (const LabelMeShape& s : labels.shapes) {
    if (IsSuctionLabel(s.label) != (task == FcnTask::kSuction)) continue;
    const Eigen::Vector2d c = window.ToCrop(LabelCenter(s));
    if (!InCrop(c, S)) continue;
    if (task == FcnTask::kSuction) {
      sample.suction_discs.push_back(SuctionDisc(c, s.label, config.suction_diameters));
    } else {
      sample.grasps.push_back(GraspRectangle::FromContactPoints(
          window.ToCrop(s.points[0]), window.ToCrop(s.points[1]), config.grasp.jaw_height_px));
    }
  }
  if (task == FcnTask::kSuction) {
    sample.targets = {RenderSuctionLabel(S, S, sample.suction_discs)};
  } else {
    GraspLabelMaps m = RenderGraspLabels(S, S, sample.grasps, config.grasp);
    sample.targets = {std::move(m.quality), std::move(m.sin2), std::move(m.cos2)};
    if (config.grasp_width_channel) sample.targets.push_back(std::move(m.width));
  }
}

// FNV-1a: a seed for one crop that does not depend on the standard library's std::hash.
std::uint64_t CropSeed(std::uint64_t seed, const std::string& name) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

std::vector<FcnSample> BuildTrainingSamples(const DatasetFrame& frame, const DepthImage& depth,
                                            FcnTask task, const SampleBuilderConfig& config) {
  config.preprocess.Validate();
  if (depth.width() != frame.labels.image_width || depth.height() != frame.labels.image_height) {
    std::ostringstream os;
    os << frame.label_path << ": depth image is " << depth.width() << " x " << depth.height()
       << " but imageWidth x imageHeight = " << frame.labels.image_width << " x "
       << frame.labels.image_height;
    throw std::invalid_argument(os.str());
  }
  if (!(config.center_jitter_px >= 0.0) || !std::isfinite(config.center_jitter_px)) {
    throw std::invalid_argument("center_jitter_px must be finite and >= 0, got " +
                                std::to_string(config.center_jitter_px));
  }
  std::vector<FcnSample> out;
  for (size_t i = 0; i < frame.labels.shapes.size(); ++i) {
    const LabelMeShape& s = frame.labels.shapes[i];
    if (IsSuctionLabel(s.label) != (task == FcnTask::kSuction)) continue;
    FcnSample sample;
    sample.name = frame.Name() + "#" + std::to_string(i);
    Eigen::Vector2d c = LabelCenter(s);
    if (config.center_jitter_px > 0.0) {
      std::mt19937_64 rng(CropSeed(config.jitter_seed, sample.name));
      std::uniform_real_distribution<double> offset(-config.center_jitter_px, config.center_jitter_px);
      const double du = offset(rng);
      c += Eigen::Vector2d(du, offset(rng));
    }
    const CropWindow window = CropWindow::CenteredAt(c.x(), c.y(), config.preprocess.crop_size);
    sample.part = frame.part;
    sample.window = window;
    try {
      sample.input = PreprocessDepth(depth, window, config.preprocess);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(frame.depth_path + ": " + sample.name + ": " + e.what());
    }
    FillTargets(sample, frame.labels, task, window, config);
    out.push_back(std::move(sample));
  }
  return out;
}

RuntimeCrop BuildRuntimeSample(const DepthImage& depth, const Eigen::Vector2d& center,
                               const SampleBuilderConfig& config) {
  config.preprocess.Validate();
  RuntimeCrop r;
  r.window = CropWindow::CenteredAt(center.x(), center.y(), config.preprocess.crop_size);
  std::ostringstream name;
  name << "runtime@(" << center.x() << ", " << center.y() << ")";
  r.sample.name = name.str();
  r.sample.window = r.window;
  r.sample.input = PreprocessDepth(depth, r.window, config.preprocess);
  return r;
}

std::vector<FcnSample> BuildDatasetSamples(const std::vector<DatasetFrame>& frames, FcnTask task,
                                           const SampleBuilderConfig& config,
                                           std::vector<DatasetIssue>* skipped) {
  std::vector<FcnSample> out;
  for (const DatasetFrame& f : frames) {
    try {
      const DepthImage depth = LoadFrameDepth(f);
      auto samples = BuildTrainingSamples(f, depth, task, config);
      for (auto& s : samples) out.push_back(std::move(s));
    } catch (const std::exception& e) {
      if (skipped == nullptr) throw;
      skipped->push_back({f.depth_path, e.what()});
    }
  }
  return out;
}

}  // namespace tracepick::perception
