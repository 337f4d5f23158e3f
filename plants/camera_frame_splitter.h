#pragma once

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::plants {

/// Splits a plant's CameraFrame into the pieces perception blocks take:
///
///                                         ┌─────────────────────┐ ──▶ depth (perception::DepthImage)
///   camera_frame (plants::CameraFrame) ──▶ │ CameraFrameSplitter │ ──▶ intrinsics (perception::CameraIntrinsics)
///                                         └─────────────────────┘ ──▶ X_RC (Eigen::Isometry3d)
///
/// Direct feedthrough, computed on demand: nothing is rendered or copied until someone asks.
class CameraFrameSplitter final : public systems::LeafSystem {
 public:
  CameraFrameSplitter();
};

}  // namespace tracepick::plants
