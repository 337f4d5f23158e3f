#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/perception/calibration/calibration_files.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::tracepen {

/// The calibration procedure of thesis 3.3.1 in simulation: the pen sits in an adapter on the
/// flange (tip at p_E_tip in the flange frame E), the robot moves to `poses` flange poses (tip
/// positions area-uniform in a box, flange pointing down, random yaw), each reached by UR IK
/// and recorded through forward kinematics; the robot reports p_R = X_RE p_E_tip (+ robot noise)
/// and the tracker p_P = X_RP^-1 p_R (+ lighthouse noise growing from its sweet spot).
struct PenCalibrationSimConfig {
  Eigen::Isometry3d X_RP{Eigen::Isometry3d::Identity()};  ///< truth
  Eigen::Vector3d p_E_tip{0.0, 0.0, 0.12};                ///< adapter geometry (m)
  int poses{8};
  Eigen::Vector3d box_centre_R{0.7, 0.0, 0.3};
  Eigen::Vector3d box_half_size{0.25, 0.3, 0.15};
  double robot_sigma_m{0.0001};       ///< UR repeatability ~0.1 mm, per axis
  double tracker_sigma_m{0.0005};     ///< per axis at the sweet spot
  double tracker_sigma_per_m{0.0};    ///< growth with distance from the sweet spot
  Eigen::Vector3d sweet_spot_P{Eigen::Vector3d::Zero()};
  std::uint64_t seed{1};
};

struct PenCalibrationSimResult {
  perception::PointPairs pairs;        ///< what both systems recorded
  std::vector<Eigen::Vector3d> p_R_true;  ///< the true tip positions
  std::vector<motion::Vector6d> q;     ///< the joint configurations used
};

/// Throws std::invalid_argument for poses < 3 or non-finite settings, std::runtime_error if IK
/// finds no reachable pose after many tries.
PenCalibrationSimResult SimulatePenCalibration(const PenCalibrationSimConfig& config,
                                               const motion::UrKinematics& robot = motion::UrKinematics());

}  // namespace tracepick::tracepen
