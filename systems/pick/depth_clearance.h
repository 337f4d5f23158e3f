#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/motion/collision/robot_link_poses.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::pick {

struct DepthClearanceOptions {
  /// The links checked: this one and everything it carries (the gripper, its pad, fingers and
  /// camera: what comes close to the parts; the arm above is checked against the static cell).
  std::string root_link{"gripper_body"};
  /// Spacing (m) of the sample points on the links' collision surfaces.
  double sample_spacing{0.006};
  /// A sample point more than this (m) behind the surface the camera saw collides. Above the
  /// D435's ~1 mm depth noise at 0.45 m, below any part's thickness that matters here.
  double margin{0.003};
  /// Where the depth has a hole, the nearest surface within this many pixels stands for it.
  int hole_radius_px{4};
  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

/// What a depth-clearance check found: nothing, or the first link point inside the seen scene.
struct DepthClearanceResult {
  bool clear{true};
  std::string link;          ///< the colliding link
  double depth_behind{0.0};  ///< how far (m) behind the seen surface it is
  Eigen::Vector2d pixel{Eigen::Vector2d::Zero()};
  std::string Describe() const;  ///< "clear", or a sentence naming the link, depth and pixel
};

/// Collision checking of the tool against the scene a depth image shows: the parts in the bin,
/// which the motion planner's static cell model (table, bin) does not contain — MoveIt's
/// occupancy map of a depth camera, as a height map seen from the capture pose.
///
/// Everything behind the surface the camera saw counts as occupied (parts are solid as seen from
/// above); a hole in the depth takes the nearest surface around it; what lies outside the image
/// or in a wide hole counts as free (the static cell check covers the bin). The tool's collision shapes are sampled once (box faces, cylinder
/// mantles and caps, spheres) in their link frames; a check poses them by forward kinematics,
/// projects every sample into the frame and compares its z-depth with the depth there. Const and
/// thread-safe.
class DepthClearanceChecker {
 public:
  /// Throws std::invalid_argument when the model lacks the root link or it carries no collision
  /// shapes.
  explicit DepthClearanceChecker(const motion::RobotModel& model, DepthClearanceOptions options = {});

  const DepthClearanceOptions& options() const { return options_; }
  int num_samples() const { return static_cast<int>(samples_.size()); }

  /// q: the RobotLinkPoses positions (six arm joints, then finger_left_joint). A frame without
  /// depth is clear (nothing is known). `pad`: the vacuum cup on the gripper (only its shapes of
  /// those plants::PadOfCollision names are checked); none: every cup's.
  DepthClearanceResult Check(const Eigen::VectorXd& q, const plants::CameraFrame& frame,
                             std::optional<plants::PadSize> pad = std::nullopt) const;

 private:
  struct Sample {
    int link;  // index into poses_' links
    Eigen::Vector3d p_L;
    std::optional<plants::PadSize> pad;  // the cup it belongs to, if any
  };
  DepthClearanceOptions options_;
  motion::RobotLinkPoses poses_;
  std::vector<Sample> samples_;
};

}  // namespace tracepick::pick
