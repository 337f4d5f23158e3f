#pragma once

#include <memory>
#include <optional>
#include <string>

#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/hardware/hardware_plant.h"
#include "tracepick/plants/hardware/modbus_gripper.h"
#include "tracepick/plants/hardware/tracepen_config.h"
#include "tracepick/plants/hardware/ur_robot_driver.h"

namespace tracepick::hardware {

/// Everything cell.yaml says (the format is documented in plants/hardware/README.md).
struct CellHardwareConfig {
  HardwarePlantOptions plant;
  UrDriverConfig robot;
  int secondary_port{30002};
  std::string joint_limits{"thesis_table_4_1"};  ///< named JointLimits set for the client-side limits
  std::optional<ModbusGripperConfig> gripper;     ///< absent: no gripper
  std::string camera_type{"none"};                ///< none | replay | aravis
  std::string camera_replay;                      ///< replay: index YAML (relative to cell.yaml)
  std::string camera_aravis_id;                   ///< aravis: device id (empty: first)
  TracePenConfig tracepen;                        ///< files resolved relative to cell.yaml
  /// robot.home (rad): `tracepick run` moves there with a movej before the pick diagram
  /// streams (the arm starts wherever the operator left it); absent: no movej.
  std::optional<plants::ArmVector> home_q;
  double movej_speed{0.25};  ///< robot.movej_speed: fraction (0, 1] of the joint limits for that movej
  /// The cell's geometry for the motion planner's collision model (the `cell:` section: table
  /// and bin, onto the bullet::CellConfig fields the checker and the ready pose use). Without
  /// the section: bullet::CellConfig{} (the simulated cell's layout).
  bullet::CellConfig geometry;
  bool has_geometry{false};
  /// The pick diagram's settings (the `tracepick simulate` config format: policy, models,
  /// sequencer, planner), resolved relative to cell.yaml; "" = the defaults.
  std::string pick_config;
};

/// The connected drivers of a cell, shared by every HardwarePlant made from them (a run builds
/// one pick diagram, and so one plant block, per cycle; the connections stay up).
struct HardwareDrivers {
  HardwarePlantOptions options;
  std::shared_ptr<RobotInterface> robot;
  std::shared_ptr<GripperInterface> gripper;       ///< null: no gripper
  std::shared_ptr<DepthCameraInterface> camera;    ///< null: no camera
  std::unique_ptr<HardwarePlant> MakePlant() const;
};

/// Parses a cell.yaml; throws std::invalid_argument naming the file, the key and the value.
CellHardwareConfig LoadCellConfig(const std::string& path);
CellHardwareConfig ParseCellConfig(const std::string& yaml_text, const std::string& source = "<string>",
                                   const std::string& base_dir = ".");

/// Connects the drivers of `config` (as MakeHardwarePlant) without making a plant.
HardwareDrivers ConnectHardwareDrivers(const CellHardwareConfig& config);

/// Connects the drivers of `config` (robot: RTDE + secondary interface; gripper: Modbus;
/// camera) and builds the plant; the robot cycles on its own thread when
/// plant.robot_cycles_itself. Throws what the drivers throw when a device is unreachable.
std::unique_ptr<HardwarePlant> MakeHardwarePlant(const CellHardwareConfig& config);

}  // namespace tracepick::hardware
