#include "tracepick/systems/tracepen/pen_calibration_simulation.h"

#include <cmath>
#include <stdexcept>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"

namespace tracepick::tracepen {

PenCalibrationSimResult SimulatePenCalibration(const PenCalibrationSimConfig& config, const motion::UrKinematics& robot) {
  if (config.poses < 3) throw std::invalid_argument("SimulatePenCalibration: poses must be >= 3, got " + std::to_string(config.poses));
  if (!config.p_E_tip.allFinite() || !config.box_centre_R.allFinite() || !config.box_half_size.allFinite() ||
      !(config.robot_sigma_m >= 0.0) || !(config.tracker_sigma_m >= 0.0) || !(config.tracker_sigma_per_m >= 0.0)) {
    throw std::invalid_argument("SimulatePenCalibration: non-finite or negative setting");
  }
  RandomGenerator rng(config.seed);
  const motion::JointLimits limits = motion::JointLimits::Ur10Default();
  motion::Vector6d seed;
  seed << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  const Eigen::Isometry3d X_PR = config.X_RP.inverse();
  PenCalibrationSimResult out;
  int tries = 0;
  while (static_cast<int>(out.q.size()) < config.poses) {
    if (++tries > 100 * config.poses) throw std::runtime_error("SimulatePenCalibration: no reachable pose in the box");
    Eigen::Vector3d p_tip = config.box_centre_R;
    for (int k = 0; k < 3; ++k) p_tip[k] += config.box_half_size[k] * (2.0 * rng.Uniform() - 1.0);
    // Flange z down (the pen points at the table), random yaw and some tilt for diversity.
    const double yaw = (2.0 * rng.Uniform() - 1.0) * M_PI;
    const double tilt = 0.3 * (2.0 * rng.Uniform() - 1.0);
    Eigen::Isometry3d X_RE = Eigen::Isometry3d::Identity();
    X_RE.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI + tilt, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    X_RE.translation() = p_tip - X_RE.linear() * config.p_E_tip;
    const motion::UrIkResult ik = robot.SolveFlange(X_RE, seed, limits);
    if (!ik.ok()) continue;
    const motion::Vector6d q = ik.best().q;
    // The robot reports its tip through forward kinematics of the joints it reached.
    const Eigen::Vector3d p_R_true = robot.CalcFlangePose(q) * config.p_E_tip;
    const Eigen::Vector3d robot_noise(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    const Eigen::Vector3d p_P_true = X_PR * p_R_true;
    const double sigma = config.tracker_sigma_m + config.tracker_sigma_per_m * (p_P_true - config.sweet_spot_P).norm();
    const Eigen::Vector3d tracker_noise(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    out.q.push_back(q);
    out.p_R_true.push_back(p_R_true);
    out.pairs.p_R.push_back(p_R_true + config.robot_sigma_m * robot_noise);
    out.pairs.p_P.push_back(p_P_true + sigma * tracker_noise);
  }
  return out;
}

}  // namespace tracepick::tracepen
