#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/color_image.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/label_image.h"

/// The plant port contract: the port names, types and units that the Bullet plant
/// (plants/bullet) and the hardware plant (plants/hardware) both implement, so one pick diagram
/// runs against either. A plant is a LeafSystem with (at least) these ports:
///
///   inputs                                    outputs
///   joint_position_command   (6, rad)         joint_position    (6, rad)
///   joint_velocity_command   (6, rad/s, opt.) joint_velocity    (6, rad/s)
///   gripper_command          (GripperCommand) gripper_state     (GripperState)
///                                             X_R_tcp, X_R_tcp_s, X_R_tcp_c (Eigen::Isometry3d)
///                                             camera_frame      (CameraFrame)
///                                             geometry_poses    (GeometryPoses)      sim only
///                                             cheat_part_poses  (PartPoses)          sim only
///
/// "cheat_" marks ground truth a real cell cannot give: use it for evaluation and for the
/// simulated operator, never inside a controller you will run on hardware.
namespace tracepick::plants {

inline constexpr int kArmJointCount = 6;
using ArmVector = Eigen::Matrix<double, kArmJointCount, 1>;

namespace port_names {
inline constexpr const char* kJointPositionCommand = "joint_position_command";
inline constexpr const char* kJointVelocityCommand = "joint_velocity_command";
inline constexpr const char* kGripperCommand = "gripper_command";
inline constexpr const char* kJointPosition = "joint_position";
inline constexpr const char* kJointVelocity = "joint_velocity";
inline constexpr const char* kGripperState = "gripper_state";
inline constexpr const char* kXRTcp = "X_R_tcp";
inline constexpr const char* kXRTcpS = "X_R_tcp_s";
inline constexpr const char* kXRTcpC = "X_R_tcp_c";
inline constexpr const char* kCameraFrame = "camera_frame";
inline constexpr const char* kGeometryPoses = "geometry_poses";
inline constexpr const char* kCheatPartPoses = "cheat_part_poses";
}  // namespace port_names

/// The vacuum pads of the modular gripper (thesis 4.2.1): outer diameters 30, 10 and 6 mm.
enum class PadSize { kLarge, kMedium, kSmall };
/// Pad outer diameter (m).
double PadDiameter(PadSize pad);
/// "L", "M" or "S" (the thesis's suctionL/M/S label groups).
const char* PadName(PadSize pad);
/// Parses "L"/"M"/"S" (also "large"/"medium"/"small"); throws std::invalid_argument naming the text.
PadSize ParsePadSize(const std::string& text);
/// The pad a robot collision shape belongs to, by its URDF name: "pad_L", "pad_M", "pad_S", or
/// one of those followed by "_" and anything ("pad_M_fitting"). A gripper with interchangeable
/// cups describes each cup so; the plant and the planner use the shapes of the pad in use only,
/// and a tool that ignores the names sees all cups at once (their envelope). Other names: none.
std::optional<PadSize> PadOfCollision(const std::string& collision_name);

/// A gripper goal with the fields of thesis table 4.2 (the ROS action goal of the thesis's
/// gripper server), plus the pad selection of the modular gripper.
struct GripperCommand {
  // Parallel jaw.
  bool inside_grip{false};   ///< jaws first close, then open onto an inner surface
  bool outside_grip{false};  ///< jaws first open, then close onto the part
  int speed_mm_s{60};        ///< 2 - 120 mm/s
  int force_n{5};            ///< 1 - 10 N
  int distance_mm{40};       ///< 0 - 40 mm: the jaw opening to move to
  // Vacuum.
  bool activate_module{false};  ///< vacuum on
  int module_strength{255};     ///< 0 - 255, scales the vacuum level
  PadSize pad{PadSize::kLarge};

  /// Throws std::invalid_argument naming the field, its value and its range, for a value outside
  /// table 4.2, or inside_grip and outside_grip both set.
  void Validate() const;
  bool operator==(const GripperCommand& o) const;
};

/// What a gripper reports back.
struct GripperState {
  // Parallel jaw.
  double jaw_width_m{0.0};  ///< distance between the fingers
  double jaw_force_n{0.0};  ///< grip force currently applied
  bool object_detected{false};
  // Vacuum.
  bool vacuum_on{false};
  bool sealed{false};           ///< the pad rim seals on a surface
  double vacuum_level{0.0};     ///< 0 (ambient) - 1 (full vacuum), like a pressure switch reading
  bool part_attached{false};    ///< sim: a part hangs on the pad
  std::int32_t attached_part_id{0};  ///< sim: its id (0: none)
  PadSize pad{PadSize::kLarge};
};

/// One depth capture of the eye-in-hand camera, with what is needed to use it.
struct CameraFrame {
  perception::DepthImage depth{1, 1};
  perception::CameraIntrinsics intrinsics{1, 1, 1.0, 1.0, 0.0, 0.0};
  Eigen::Isometry3d X_RC{Eigen::Isometry3d::Identity()};  ///< camera pose at capture
  double timestamp{0.0};                                   ///< s, plant time of capture
  std::optional<perception::ColorImage> color;             ///< flat-shaded in sim
  std::optional<perception::LabelImage> cheat_part_ids;    ///< sim only: part id per pixel
};

/// The pose of one geometry (robot link, gripper, bin, part) in R, for renderers and evaluation.
struct GeometryPose {
  std::string name;
  Eigen::Isometry3d X_RG{Eigen::Isometry3d::Identity()};
};
using GeometryPoses = std::vector<GeometryPose>;

/// Ground truth of a part in the scene (sim only).
struct PartPose {
  std::int32_t id{0};     ///< >= 1, as in CameraFrame::cheat_part_ids
  std::string type;       ///< catalogue name, e.g. "housing"
  Eigen::Isometry3d X_RP{Eigen::Isometry3d::Identity()};
};
using PartPoses = std::vector<PartPose>;

}  // namespace tracepick::plants
