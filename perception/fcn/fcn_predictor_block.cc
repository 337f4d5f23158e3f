#include "tracepick/perception/fcn/fcn_predictor_block.h"

#include <stdexcept>
#include <string>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"

namespace tracepick::perception {

using systems::Context;

FcnPredictorBlock::FcnPredictorBlock(std::shared_ptr<const FcnPredictor> predictor)
    : predictor_(std::move(predictor)) {
  if (!predictor_) throw std::invalid_argument("FcnPredictorBlock: the predictor is null");
  const CameraIntrinsics model = CameraIntrinsics::RealSenseD435iDepth640x480();
  DeclareAbstractInputPort("depth", DepthImage(model.width(), model.height()));
  DeclareAbstractInputPort("intrinsics", model);
  DeclareVectorInputPort("roi_center", 2);
  prediction_cache_ = DeclareCacheEntry<FcnPrediction>(
      "prediction", FcnPrediction{}, [this](const Context& c, FcnPrediction* p) { CalcPrediction(c, p); },
      {all_input_ports_ticket()});
  const std::vector<systems::DependencyTicket> on_prediction{cache_entry_ticket(prediction_cache_)};
  DeclareAbstractOutputPort<SuctionCandidate>(
      "suction", SuctionCandidate{},
      [this](const Context& c, SuctionCandidate* y) { *y = EvalPrediction(c).suction; }, on_prediction);
  DeclareAbstractOutputPort<GraspCandidate>(
      "grasp", GraspCandidate{}, [this](const Context& c, GraspCandidate* y) { *y = EvalPrediction(c).grasp; },
      on_prediction);
  DeclareAbstractOutputPort<FcnCandidates>(
      "top_k", FcnCandidates{}, [this](const Context& c, FcnCandidates* y) { *y = EvalPrediction(c).top_k; },
      on_prediction);
  DeclareAbstractOutputPort<FcnQualityMaps>(
      "quality_maps", FcnQualityMaps{}, [this](const Context& c, FcnQualityMaps* y) { *y = EvalPrediction(c).maps; },
      on_prediction);
  DeclareAbstractOutputPort<FcnPrediction>(
      "status", FcnPrediction{}, [this](const Context& c, FcnPrediction* y) { *y = EvalPrediction(c); },
      on_prediction);
}

const FcnPrediction& FcnPredictorBlock::EvalPrediction(const Context& context) const {
  return EvalCacheEntry<FcnPrediction>(context, prediction_cache_);
}

void FcnPredictorBlock::CalcPrediction(const Context& context, FcnPrediction* prediction) const {
  const auto& depth = get_input_port(0).Eval<DepthImage>(context);
  const auto& intrinsics = get_input_port(1).Eval<CameraIntrinsics>(context);
  const Eigen::VectorXd& roi = get_input_port(2).Eval(context);
  const std::string who = "FcnPredictorBlock '" + GetPathName() + "': ";
  if (depth.width() != intrinsics.width() || depth.height() != intrinsics.height()) {
    throw std::invalid_argument(who + "the depth image is " + std::to_string(depth.width()) + " x " +
                                std::to_string(depth.height()) + " px but the intrinsics are for " +
                                std::to_string(intrinsics.width()) + " x " + std::to_string(intrinsics.height()));
  }
  try {
    *prediction = predictor_->Predict(depth, Eigen::Vector2d(roi(0), roi(1)));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
}

}  // namespace tracepick::perception
