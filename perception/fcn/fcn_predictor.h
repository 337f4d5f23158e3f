#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/fcn/fcn_network.h"
#include "tracepick/perception/fcn/fcn_precision.h"
#include "tracepick/perception/float_image.h"
#include "tracepick/perception/grasp_candidates.h"
#include "tracepick/perception/labels/preprocessing.h"

namespace tracepick::perception {

class NetworkPairRunner;

/// The candidates live in the torch-free proposer contract (grasp_candidates.h); the FCN's name
/// for them stays. Here each list holds the top-k local maxima of a smoothed quality map, the
/// quality is the smoothed network output and width_px comes from the width channel.
using FcnCandidates = GraspCandidates;

/// The smoothed network outputs in crop pixels (for visualization) and where the crop lies in
/// the full image. A map is empty (0 x 0) when its model is absent.
struct FcnQualityMaps {
  CropWindow window;
  FloatImage suction_quality;
  FloatImage grasp_quality;
  FloatImage grasp_angle;     ///< rad
  FloatImage grasp_width_px;
};

enum class FcnPredictionStatus {
  kOk,
  kNoModel,           ///< (block) nothing to run
  kRoiOutsideImage,   ///< the ROI centre is not a pixel of the depth image
  kNoValidDepth,      ///< the crop holds no valid depth
};
const char* FcnPredictionStatusName(FcnPredictionStatus status);

struct FcnPrediction {
  FcnPredictionStatus status{FcnPredictionStatus::kNoModel};
  std::string message;  ///< why, when not kOk
  SuctionCandidate suction;
  GraspCandidate grasp;
  FcnCandidates top_k;
  FcnQualityMaps maps;

  bool ok() const { return status == FcnPredictionStatus::kOk; }
};

struct FcnPredictorConfig {
  PreprocessConfig preprocess;    ///< must be the models' (FcnPredictor::FromFiles takes theirs)
  double quality_sigma_px{2.0};   ///< GG-CNN: Gaussian sigma 2 on quality and angle, 1 on width
  double angle_sigma_px{2.0};     ///< applied to the sin/cos maps before atan2
  double width_sigma_px{1.0};
  int peak_min_distance_px{10};   ///< GG-CNN uses 20 px on 300 px inputs; 10 for 156 px crops
  float peak_threshold{0.2f};     ///< GG-CNN's; top_k keeps only peaks above it (the best is always kept)
  int top_k{5};
  /// Candidates only this far (px) from the crop's centre, where the ROI lies unless the crop is
  /// clipped at the image border: the operator chose the part there, and peaks on neighbours are
  /// wasted candidates. 0: anywhere in the crop.
  double max_peak_distance_px{0.0};
  double grasp_max_width_px{150.0};  ///< scale of the width channel
  /// Inference precision of the models FromFiles loads (fcn_precision.h); ignored by the
  /// constructor, which takes the networks as they are.
  FcnPrecision precision{FcnPrecision::kFloat32};
  /// Run both networks at once on two worker threads with one libtorch thread each
  /// (NetworkPairRunner): the faster way on two free cores, e.g. one pick cell in real time; off
  /// where trials already run one per core (tracepick simulate).
  bool parallel_networks{false};

  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

/// Runs the suction and/or grasp network on the crop around the ROI centre (the TracePen pixel,
/// thesis 4.3.1) and turns the maps into candidates as GG-CNN does: Gaussian smoothing, local
/// maxima, top-k; theta = 0.5 atan2(sin 2 theta, cos 2 theta) of the smoothed sin/cos maps.
/// Candidates are in full-image pixels (CropWindow::ToFull), also for crops that reach over the
/// image border (outside pixels are holes, preprocessing.h).
///
/// Thread-safe: Predict is const and keeps no per-call state; the networks are shared (with
/// parallel_networks, concurrent calls take turns on the one pair of workers).
class FcnPredictor {
 public:
  /// Either network may be null, not both (std::invalid_argument). A suction network must have 1
  /// output channel, a grasp network 3 (quality, sin, cos) or 4 (+ width).
  FcnPredictor(std::shared_ptr<const FcnNetwork> suction, std::shared_ptr<const FcnNetwork> grasp,
               const FcnPredictorConfig& config = {});

  /// Loads model files (fcn_model_file.h; either path may be empty) and takes the preprocessing
  /// and width scale from their metadata; two models with different preprocessing are refused
  /// (std::runtime_error naming both files). `config`'s other fields are kept.
  static FcnPredictor FromFiles(const std::string& suction_path, const std::string& grasp_path,
                                FcnPredictorConfig config = {});

  const FcnPredictorConfig& config() const { return config_; }
  bool has_suction() const { return suction_ != nullptr; }
  bool has_grasp() const { return grasp_ != nullptr; }

  /// Crop, preprocess, run, post-process. Data failures (ROI outside the image, no valid depth in
  /// the crop) are a status, never an exception or NaN; a non-finite ROI throws
  /// std::invalid_argument.
  FcnPrediction Predict(const DepthImage& depth, const Eigen::Vector2d& roi_center) const;

  /// Runs on a ready network input (crop_size x crop_size, finite) taken at `window`. Throws
  /// std::invalid_argument naming the size for a wrong input size or a non-finite value.
  FcnPrediction PredictCrop(const FloatImage& input, const CropWindow& window) const;

  /// Post-processing alone (for tests and other networks): outputs are the network channels.
  FcnPrediction PostProcess(const std::vector<FloatImage>* suction_outputs,
                            const std::vector<FloatImage>* grasp_outputs, const CropWindow& window) const;

 private:
  std::shared_ptr<const FcnNetwork> suction_;
  std::shared_ptr<const FcnNetwork> grasp_;
  FcnPredictorConfig config_;
  std::shared_ptr<NetworkPairRunner> runner_;  ///< with parallel_networks and both networks
};

}  // namespace tracepick::perception
