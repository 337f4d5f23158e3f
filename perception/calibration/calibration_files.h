#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/perception/calibration/rigid_registration.h"

namespace tracepick::perception {

/// Point pairs for the pen-to-robot calibration: the same physical point measured in the
/// tracker frame P and in the robot base R (m).
struct PointPairs {
  std::vector<Eigen::Vector3d> p_P;
  std::vector<Eigen::Vector3d> p_R;
};

/// Reads a CSV with a header row naming (at least) the columns p_x,p_y,p_z,r_x,r_y,r_z in any
/// order (other columns are ignored; blank lines and lines starting with '#' are skipped).
/// Throws std::runtime_error naming the file, line and column for a missing file, a missing
/// column, a short row or a value that is not a finite number.
PointPairs ReadPointPairsCsv(const std::string& path);

/// Writes the pen calibration as JSON: {"X_RP": 4x4 row-major nested lists, "rms_m": number,
/// "residuals_m": [one per pair], "method": "three-point" | "lstsq"}. Throws std::runtime_error
/// naming the file when it cannot be written.
void WriteRigidFitJson(const std::string& path, const RigidFit& fit);

/// Reads back the "X_RP" of such a file (checked to be a rigid transform). Throws
/// std::runtime_error naming the file and field.
Eigen::Isometry3d ReadPoseJson(const std::string& path, const std::string& field);

/// 4x4 row-major nested lists <-> pose, for the JSON files (text form for tests and the CLI).
std::string PoseToJsonRows(const Eigen::Isometry3d& X);

}  // namespace tracepick::perception
