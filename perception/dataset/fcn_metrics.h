#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/dataset/fcn_sample.h"
#include "tracepick/perception/float_image.h"
#include "tracepick/perception/labels/grasp_rectangle.h"

namespace tracepick::perception {

/// The best pixel of a quality map: the maximum (first in row-major order on ties). Throws
/// std::invalid_argument for an empty map or one with a non-finite value (naming the pixel).
struct BestPixel {
  Eigen::Vector2d uv{Eigen::Vector2d::Zero()};
  double quality{0.0};
};
BestPixel FindBestPixel(const FloatImage& quality);

/// Thesis criterion (5.1): a suction proposal succeeds if the predicted best pixel lies inside
/// the label area, i.e. within one of the labelled discs (distance <= radius).
bool SuctionSuccess(const Eigen::Vector2d& uv, const std::vector<Eigen::Vector3d>& discs);

/// A decoded grasp prediction at the best quality pixel: theta = 0.5 atan2(sin, cos) there; the
/// width from the width map (times max_width_px) or, without a width map, `default_width_px`.
struct GraspPrediction {
  GraspRectangle rect;
  double quality{0.0};
};
struct GraspDecodeConfig {
  double max_width_px{150.0};      ///< the scale of the width channel (GraspLabelConfig)
  double default_width_px{60.0};   ///< used when there is no width map
  double jaw_height_px{20.0};      ///< predicted rectangle height (GG-CNN uses width / 2)
  /// Gaussian smoothing (sigma, px) of the quality map before taking the best pixel, as GG-CNN's
  /// post-processing (sigma 2); 0 = the raw maximum (thesis). The angle and width are read at the
  /// best pixel from the unsmoothed maps.
  double quality_smoothing_sigma_px{0.0};
};
/// `width` may be nullptr. All maps must be the same size (std::invalid_argument otherwise); a
/// negative smoothing sigma is refused the same way.
GraspPrediction DecodeGrasp(const FloatImage& quality, const FloatImage& sin2,
                            const FloatImage& cos2, const FloatImage* width,
                            const GraspDecodeConfig& config);

/// Grasp criteria. GG-CNN / Cornell rectangle metric: success if, for at least one labelled
/// rectangle, the angle difference is within 30 deg AND IoU > 0.25. Position-only success: the
/// predicted centre lies inside one of the labelled rectangles (the thesis's observation that
/// positions were right while angles were not).
struct GraspOutcome {
  bool success{false};
  bool position_success{false};
  double best_iou{0.0};  ///< the largest IoU over rectangles within the angle threshold (0 if none)
};
struct GraspCriteria {
  double max_angle_difference_rad{30.0 * 3.14159265358979323846 / 180.0};
  double min_iou{0.25};
};
GraspOutcome EvaluateGrasp(const GraspRectangle& predicted,
                           const std::vector<GraspRectangle>& labelled,
                           const GraspCriteria& criteria = {});

/// Per-part aggregation (thesis table 5.1) and the `tracepick evaluate` JSON contract:
///   {"samples": N, "suction_samples": n_s, "grasp_samples": n_g,
///    "suction_success_rate": r|null, "grasp_success_rate": r|null,
///    "grasp_position_success_rate": r|null,
///    "per_part": {"<part>": {"samples", "suction_success_rate", "grasp_success_rate",
///                            "grasp_position_success_rate"}}}
/// A rate with no samples is null (std::nullopt), never NaN. `samples` counts evaluated samples
/// of both tasks; an empty part name is reported as "(none)".
class FcnEvaluation {
 public:
  void AddSuction(const std::string& part, bool success);
  void AddGrasp(const std::string& part, const GraspOutcome& outcome);

  struct Counts {
    int suction_samples{0}, suction_successes{0};
    int grasp_samples{0}, grasp_successes{0}, grasp_position_successes{0};
    int samples() const { return suction_samples + grasp_samples; }
    std::optional<double> suction_success_rate() const;
    std::optional<double> grasp_success_rate() const;
    std::optional<double> grasp_position_success_rate() const;
  };
  const Counts& total() const { return total_; }
  const std::map<std::string, Counts>& per_part() const { return per_part_; }

  /// The JSON above (pretty-printed, 2-space indent).
  std::string ToJson() const;
  /// A text table like thesis table 5.1: part | samples | suction % | grasp % | position %.
  std::string ToTable() const;

 private:
  Counts total_;
  std::map<std::string, Counts> per_part_;
};

}  // namespace tracepick::perception
