#pragma once

#include <memory>
#include <string>

#include "tracepick/plants/hardware/depth_camera_interface.h"
#include "tracepick/plants/hardware/gripper_interface.h"
#include "tracepick/plants/hardware/hardware_fault.h"
#include "tracepick/plants/hardware/robot_interface.h"
#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::motion {
class KinematicChain;
class RobotModel;
}  // namespace tracepick::motion

namespace tracepick::hardware {

struct HardwarePlantOptions {
  double control_period{0.002};  ///< s between updates (the robot's cycle)
  double camera_period{0.5};     ///< s between camera captures (<= 0: every update)
  std::string urdf_path;         ///< for X_R_tcp*, X_RC (empty: models/ur10/ur10.urdf)
  std::string root_link{"base_link"};
  /// true: the robot driver cycles on its own thread (UrRobotDriver::RunInBackground), so its
  /// watchdog also catches a diagram that stops updating; the plant then only commands.
  bool robot_cycles_itself{false};
};

/// Everything the plant measured in its last update (its abstract state).
struct HardwareMeasurement {
  plants::ArmVector q{plants::ArmVector::Zero()};
  plants::ArmVector qd{plants::ArmVector::Zero()};
  plants::GripperState gripper;
  plants::CameraFrame camera;
  bool has_camera_frame{false};
  double last_capture_time{-1e300};
  HardwareFault fault;
};

/// The real cell as a framework block with the plant port contract (plants/plant_ports.h) minus
/// the sim-only truth ports, plus `fault`:
///
///   inputs                                   outputs
///   joint_position_command (6, rad)          joint_position (6), joint_velocity (6)
///   joint_velocity_command (6, rad/s, opt.)  gripper_state (GripperState)
///   gripper_command (GripperCommand)         X_R_tcp, X_R_tcp_s, X_R_tcp_c (FK of the measured q)
///                                            camera_frame (CameraFrame), fault (HardwareFault)
///
/// One periodic unrestricted update every control_period: command the robot (limits checked by
/// the driver), cycle it, send a changed gripper goal, poll the gripper, capture a camera frame
/// every camera_period, and store what was measured. All outputs read that state only (no
/// direct feedthrough). Any driver error (an invalid gripper goal included) latches a fault in
/// the robot driver, which stops the arm; the update itself succeeds so the diagram sees the
/// fault on its port. Nothing moves again until ResetFault.
///
/// Drivers are injected (interfaces), so the plant runs against loopback peers in tests; a real
/// cell is assembled from cell.yaml by MakeHardwarePlantFromCellYaml (cell_config_yaml.h).
/// Hardware is not per-context: one plant drives one cell from one context.
class HardwarePlant final : public systems::LeafSystem {
 public:
  HardwarePlant(HardwarePlantOptions options, std::shared_ptr<RobotInterface> robot,
                std::shared_ptr<GripperInterface> gripper = nullptr, std::shared_ptr<DepthCameraInterface> camera = nullptr);
  ~HardwarePlant() override;

  const HardwarePlantOptions& options() const { return options_; }
  RobotInterface& robot() const { return *robot_; }
  /// Clears the latched fault in the drivers and in `context`'s state.
  void ResetFault(systems::Context* context) const;
  /// Copies what the drivers measured last (q, qd, fault) into `context`'s state, so blocks that
  /// read the plant before its first update (at t0, all updates are simultaneous) see where the
  /// arm is, not q = 0. The default state is taken from the robot when the plant is made.
  void ReadRobotState(systems::Context* context) const;

 private:
  systems::EventStatus Update(const systems::Context& context, systems::State* state) const;
  const HardwareMeasurement& M(const systems::Context& context) const;
  Eigen::Isometry3d Fk(const motion::KinematicChain& chain, const plants::ArmVector& q) const;

  HardwarePlantOptions options_;
  std::shared_ptr<RobotInterface> robot_;
  std::shared_ptr<GripperInterface> gripper_;
  std::shared_ptr<DepthCameraInterface> camera_;
  std::unique_ptr<motion::RobotModel> model_;
  std::unique_ptr<motion::KinematicChain> chain_tcp_, chain_tcp_s_, chain_tcp_c_;
  int q_cmd_port_ = -1, v_cmd_port_ = -1, gripper_cmd_port_ = -1;
  int measurement_ = -1;
};

}  // namespace tracepick::hardware
