#include "tracepick/systems/motion/cartesian/cartesian_line.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tracepick::motion {
namespace {

void CheckPositiveFinite(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    std::ostringstream message;
    message << "PlanCartesianLine: options." << name << " must be positive and finite, got " << value;
    throw std::logic_error(message.str());
  }
}

// Finite entries, an orthonormal right-handed rotation and a bottom row (0 0 0 1).
bool IsValidPose(const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9)) return false;
  return R.determinant() > 0.0;
}

CartesianLineResult Reject(std::string reason, int failed_sample = -1, int num_samples = 0) {
  CartesianLineResult result;
  result.ok = false;
  result.reason = std::move(reason);
  result.failed_sample = failed_sample;
  result.num_samples = num_samples;
  return result;
}

}  // namespace

CartesianLineResult PlanCartesianLine(const UrKinematics& kinematics, const Eigen::Isometry3d& X_ET,
                                      const Eigen::Isometry3d& X_RT_start, const Eigen::Isometry3d& X_RT_goal,
                                      const Eigen::Ref<const Eigen::VectorXd>& q_start, const JointLimits& limits,
                                      const CartesianLineOptions& options) {
  CheckPositiveFinite(options.max_translation_step, "max_translation_step");
  CheckPositiveFinite(options.max_rotation_step, "max_rotation_step");
  CheckPositiveFinite(options.max_joint_step, "max_joint_step");
  CheckPositiveFinite(options.start_tolerance, "start_tolerance");
  if (q_start.size() != 6) {
    throw std::logic_error("PlanCartesianLine: q_start must have 6 entries, got " + std::to_string(q_start.size()));
  }
  if (limits.size() != 6) {
    throw std::logic_error("PlanCartesianLine: limits '" + limits.name() + "' must have 6 joints, got " +
                           std::to_string(limits.size()));
  }

  if (!IsValidPose(X_ET)) return Reject("the tool offset X_ET is not a finite rigid transform");
  if (!IsValidPose(X_RT_start)) return Reject("the start pose is not a finite rigid transform");
  if (!IsValidPose(X_RT_goal)) return Reject("the goal pose is not a finite rigid transform");
  if (!q_start.allFinite()) return Reject("q_start is not finite");
  if (const auto violation = limits.FindViolation(q_start)) {
    return Reject("q_start is outside the joint limits: " + violation->ToString());
  }

  const Vector6d q0 = q_start;
  const Eigen::Isometry3d X_RT_q0 = kinematics.CalcFlangePose(q0) * X_ET;
  const double start_position_error = (X_RT_q0.translation() - X_RT_start.translation()).norm();
  const double start_rotation_error =
      Eigen::AngleAxisd(X_RT_q0.linear().transpose() * X_RT_start.linear()).angle();
  if (!(start_position_error < options.start_tolerance && start_rotation_error < options.start_tolerance)) {
    std::ostringstream message;
    message << "q_start does not reproduce the start pose: FK is " << start_position_error << " m and "
            << start_rotation_error << " rad away";
    return Reject(message.str());
  }

  const Eigen::Vector3d p0 = X_RT_start.translation();
  const Eigen::Vector3d p1 = X_RT_goal.translation();
  const Eigen::Quaterniond r0(X_RT_start.linear());
  const Eigen::Quaterniond r1(X_RT_goal.linear());
  const double length = (p1 - p0).norm();
  const double angle = r0.angularDistance(r1);
  const double steps =
      std::max({1.0, std::ceil(length / options.max_translation_step), std::ceil(angle / options.max_rotation_step)});
  if (!(steps <= 1e7)) {
    return Reject("the line needs more than 1e7 samples at the given step sizes");
  }
  const int n = static_cast<int>(steps);

  CartesianLineResult result;
  result.num_samples = n + 1;
  result.waypoints.reserve(n + 1);
  result.waypoints.emplace_back(q0);
  Vector6d previous = q0;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Eigen::Isometry3d X_RT = Eigen::Isometry3d::Identity();
    if (i == n) {
      X_RT = X_RT_goal;
    } else {
      X_RT.linear() = r0.slerp(s, r1).normalized().toRotationMatrix();
      X_RT.translation() = p0 + s * (p1 - p0);
    }
    const UrIkResult ik = kinematics.SolveTool(X_RT, X_ET, previous, limits, options.ik_options);
    if (!ik.ok()) {
      std::ostringstream message;
      message << "no IK solution at sample " << i << " of " << n << " (s = " << s << ", tool at ["
              << X_RT.translation().transpose() << "]): " << ik.reason();
      return Reject(message.str(), i, n + 1);
    }
    const Vector6d q = ik.best().q;
    Vector6d::Index joint = 0;
    const double step = (q - previous).cwiseAbs().maxCoeff(&joint);
    if (!(step <= options.max_joint_step)) {
      std::ostringstream message;
      message << "joint " << joint << " moves " << step << " rad between samples " << i - 1 << " and " << i
              << " (more than " << options.max_joint_step << " rad: a branch flip near a singularity?); failed at sample "
              << i;
      return Reject(message.str(), i, n + 1);
    }
    result.waypoints.emplace_back(q);
    previous = q;
  }
  result.ok = true;
  result.reason = "ok";
  return result;
}

}  // namespace tracepick::motion
