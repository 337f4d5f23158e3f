#pragma once

#include <memory>

#include "tracepick/perception/fcn/fcn_predictor.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::perception {

/// The FCN predictor as a block (thesis 4.3.1: crop at the pen pixel, run both models):
///
///   depth (DepthImage)                ──▶ ┌──────────────────┐ ──▶ suction (SuctionCandidate)
///   intrinsics (CameraIntrinsics)     ──▶ │ FcnPredictorBlock│ ──▶ grasp (GraspCandidate)
///   roi_center (vector 2: u, v px)    ──▶ │                  │ ──▶ top_k (FcnCandidates)
///                                         └──────────────────┘ ──▶ quality_maps (FcnQualityMaps)
///                                                              ──▶ status (FcnPrediction, all of it)
///
/// One prediction per input change, cached in the context and shared by all outputs. The
/// predictor (and its networks) is shared between every context of the block, so Monte-Carlo
/// trials on many threads run one model; contexts hold no model state. Data failures (ROI
/// outside the image, no valid depth) give candidates with found == false and the status; misuse
/// (a depth image whose size is not the intrinsics') throws std::invalid_argument naming this
/// block.
class FcnPredictorBlock final : public systems::LeafSystem {
 public:
  explicit FcnPredictorBlock(std::shared_ptr<const FcnPredictor> predictor);

  const FcnPredictor& predictor() const { return *predictor_; }

 private:
  void CalcPrediction(const systems::Context& context, FcnPrediction* prediction) const;
  const FcnPrediction& EvalPrediction(const systems::Context& context) const;

  std::shared_ptr<const FcnPredictor> predictor_;
  int prediction_cache_{-1};
};

}  // namespace tracepick::perception
