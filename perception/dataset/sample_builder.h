#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/perception/dataset/fcn_sample.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/labels/label_maps.h"
#include "tracepick/perception/labels/preprocessing.h"

namespace tracepick::perception {

/// Everything that turns LabelMe + depth into FcnSamples. The FCN side stores
/// preprocess.ToString() (and these label settings) with a model.
struct SampleBuilderConfig {
  PreprocessConfig preprocess;
  SuctionDiscDiameters suction_diameters;
  GraspLabelConfig grasp;
  /// Grasp targets: 4 channels {quality, sin, cos, width} (GG-CNN) or 3 without width (thesis).
  bool grasp_width_channel{true};
  /// Training crops only: each crop's centre is moved off its label by a uniform offset of up to
  /// this many pixels per axis, drawn from (jitter_seed, frame name, shape index), so the same
  /// data gives the same crops. At run time the crop is centred on the touched pixel, not on a
  /// good one: without the offset the network learns that the crop centre is always good.
  double center_jitter_px{0.0};
  std::uint64_t jitter_seed{0};
};

/// A run-time crop: the network input and where it sits in the full image.
struct RuntimeCrop {
  FcnSample sample;  ///< input only (targets and ground truth empty)
  CropWindow window;
};

/// Training / evaluation samples of one frame (thesis 3.1.4): one sample per label of the task
/// (suction: every suction point; grasp: every grasp line), the crop centred at that label's
/// point (suction) or line midpoint (grasp), moved by config.center_jitter_px. Targets and ground truth include every label of the
/// task that falls into the crop (not just the centring one), in crop pixels. name =
/// "<frame.Name()>#<shape index>", part = frame.part. `depth` must be the frame's depth image
/// (std::invalid_argument if its size differs from imageWidth x imageHeight). A frame without
/// labels of the task gives no samples.
std::vector<FcnSample> BuildTrainingSamples(const DatasetFrame& frame, const DepthImage& depth,
                                            FcnTask task, const SampleBuilderConfig& config);

/// The run-time input: the crop centred at pixel `center` (the TracePen pixel, thesis 4.3.1).
RuntimeCrop BuildRuntimeSample(const DepthImage& depth, const Eigen::Vector2d& center,
                               const SampleBuilderConfig& config);

/// All samples of a dataset for a task, loading each frame's depth once. Frames whose depth
/// cannot be read or processed are skipped and appended to `skipped` (file, reason); with
/// `skipped` == nullptr they throw.
std::vector<FcnSample> BuildDatasetSamples(const std::vector<DatasetFrame>& frames, FcnTask task,
                                           const SampleBuilderConfig& config,
                                           std::vector<DatasetIssue>* skipped);

}  // namespace tracepick::perception
