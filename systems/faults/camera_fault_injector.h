#pragma once

#include <cstdint>

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::faults {

/// Camera faults, each drawn once per frame (per capture timestamp).
struct CameraFaultConfig {
  double drop_probability{0.0};  ///< the frame arrives without depth (a dropped USB frame)
  double holes_probability{0.0};  ///< the frame gets extra invalid-depth blobs
  int holes_per_frame{6};
  double hole_radius_px{12.0};
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// Passes camera frames through, dropping some and punching holes into others:
///
///   camera_frame (plants::CameraFrame) ──▶ ┌─────────────────────┐ ──▶ camera_frame (plants::CameraFrame)
///                                         │ CameraFaultInjector │
///                                         └─────────────────────┘
///
/// A dropped frame keeps its pose, intrinsics and timestamp but has a 1 x 1 invalid depth image
/// and no color or labels. Holes are discs of zero depth at uniformly random pixels. Which frames
/// are hit is a pure function of the context's seed (SetRandomState) and the frame's timestamp,
/// so the same capture always gets the same fault.
class CameraFaultInjector final : public systems::LeafSystem {
 public:
  explicit CameraFaultInjector(CameraFaultConfig config, std::uint64_t default_seed = 1);
  const CameraFaultConfig& config() const { return config_; }

 private:
  void SetDefaultState(const systems::Context& context, systems::State* state) const override;
  void SetRandomState(const systems::Context& context, systems::State* state, RandomGenerator* generator) const override;
  void CalcFrame(const systems::Context& context, plants::CameraFrame* frame) const;

  CameraFaultConfig config_;
  std::uint64_t default_seed_;
};

}  // namespace tracepick::faults
