#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/plant_ports.h"
#include "tracepick/plants/rendering/depth_noise.h"
#include "tracepick/plants/rendering/depth_renderer.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::bullet {

/// The simulated eye-in-hand depth camera on tcp_c.
struct SimCameraOptions {
  perception::CameraIntrinsics intrinsics{perception::CameraIntrinsics::RealSenseD435iDepth640x480()};
  rendering::RenderOptions render;        ///< labels / color on by default
  rendering::DepthNoiseParams noise;      ///< noise.enabled = false for clean depth
  std::uint64_t noise_seed{1};            ///< the image at control step k uses DeriveSeed(seed, k)
};

/// The Bullet cell as a framework block with the plant port contract of plants/plant_ports.h:
///
///   inputs                                   outputs
///   joint_position_command (6, rad)          joint_position (6), joint_velocity (6)
///   joint_velocity_command (6, rad/s, opt.)  gripper_state (GripperState)
///   gripper_command (GripperCommand)         X_R_tcp, X_R_tcp_s, X_R_tcp_c (Eigen::Isometry3d)
///                                            camera_frame (CameraFrame), geometry_poses
///                                            (GeometryPoses), cheat_part_poses (PartPoses)
///
/// One periodic discrete update every servo.control_period (2 ms): it reads the commands, runs
/// the servo and gripper controllers and steps the physics (two 1 ms steps by default). All
/// outputs depend on the discrete state only (no direct feedthrough), so the plant closes loops
/// with any controller. An unconnected joint_velocity_command means no feed-forward.
///
/// State and the Bullet world: the discrete state (one group) is the complete physical state
/// (CellWorld::GetState: joints, parts, gripper sensors, vacuum attachment, held gripper command).
/// The Bullet world is a per-context cache of that state, not state itself: each context owns its
/// own CellWorld (created on first use, never shared or copied between contexts, so contexts run
/// on separate threads). Before stepping or answering an output, the plant checks bit for bit that
/// the world still mirrors the context's state; if not (a new or copied context, a state set from
/// outside, a failed step), it rebuilds the world from the scene and loads the state. A step is
/// therefore a function of the context's state and inputs only, plus the solver's warm start,
/// which a continuous run keeps and a rebuild resets (so two runs are bit-identical when they
/// start alike and step alike).
///
/// Errors: a NaN/inf joint command, an invalid GripperCommand or an unstable simulation fail the
/// update (EventStatus::Failed with a message naming the joint, field or body; the Simulator then
/// throws and the state stays as it was). Position commands beyond the URDF limits are clamped.
class BulletPlant final : public systems::LeafSystem {
 public:
  /// Builds the cell with `scene`'s parts at their poses (e.g. from GenerateBinScene).
  /// Throws what CellWorld throws for a bad URDF, part or bin.
  BulletPlant(CellConfig config, Scene scene, SimCameraOptions camera = {});
  ~BulletPlant() override;

  const CellConfig& config() const { return config_; }
  const Scene& scene() const { return scene_; }
  const SimCameraOptions& camera_options() const { return camera_; }
  /// The initial state vector (what a new context holds).
  const Eigen::VectorXd& initial_state() const { return initial_state_; }

  /// The context's world, synchronised with its state (for tests and tools: read poses, or set up
  /// a situation with SetState and then write the world's state back with SetWorldState).
  const CellWorld& GetWorld(const systems::Context& context) const;
  /// Stores `state` (a CellWorld state of this plant's layout) into the context.
  void SetWorldState(systems::Context* context, const Eigen::VectorXd& state) const;

 private:
  struct WorldCache;
  CellWorld& SyncedWorld(const systems::Context& context) const;
  systems::EventStatus Update(const systems::Context& context, systems::DiscreteValues* next) const;
  void CalcJointPosition(const systems::Context& context, Eigen::VectorXd* y) const;
  void CalcJointVelocity(const systems::Context& context, Eigen::VectorXd* y) const;
  void CalcGripperState(const systems::Context& context, plants::GripperState* y) const;
  void CalcCameraFrame(const systems::Context& context, plants::CameraFrame* y) const;
  void CalcGeometryPoses(const systems::Context& context, plants::GeometryPoses* y) const;
  void CalcPartPoses(const systems::Context& context, plants::PartPoses* y) const;

  CellConfig config_;
  Scene scene_;
  SimCameraOptions camera_;
  Eigen::VectorXd initial_state_;
  std::vector<std::string> render_links_;  // robot links with a render mesh, in scene order
  std::unique_ptr<rendering::DepthRenderer> renderer_;
  int world_cache_ = -1;
  int q_cmd_port_ = -1, v_cmd_port_ = -1, gripper_cmd_port_ = -1;
};

}  // namespace tracepick::bullet
