#include "tracepick/systems/tracepen/hand_eye_simulation.h"

#include <stdexcept>

#include "tracepick/common/frames.h"
#include "tracepick/common/random_generator.h"
#include "tracepick/perception/calibration/rigid_registration.h"
#include "tracepick/plants/rendering/depth_renderer.h"

namespace tracepick::tracepen {

using perception::CameraIntrinsics;
using perception::ColorImage;

Eigen::Isometry3d DefaultSimulatedXEC() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, -0.2, 1.0).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.0, 0.05, 0.04);
  return X;
}

ColorImage RenderBoardImage(const HandEyeSimConfig& config, const Eigen::Isometry3d& X_RC) {
  const int s = config.supersample;
  if (s < 1 || s > 4) throw std::invalid_argument("RenderBoardImage: supersample must be 1-4, got " + std::to_string(s));
  const CameraIntrinsics& K = config.K;
  // Pixel centres at integers: u_big = s (u + 0.5) - 0.5.
  const CameraIntrinsics K_big(K.width() * s, K.height() * s, K.fx() * s, K.fy() * s, (K.cx() + 0.5) * s - 0.5,
                               (K.cy() + 0.5) * s - 0.5);
  const perception::CharucoBoardMeshes meshes = perception::BuildCharucoBoardMeshes(config.board, config.board.square_length);
  rendering::RenderScene scene;
  scene.Add({meshes.white, 1, perception::Rgb{255, 255, 255}});
  scene.Add({meshes.black, 2, perception::Rgb{0, 0, 0}});
  const rendering::DepthRenderer renderer(std::move(scene));
  rendering::RenderOptions options;
  options.labels = false;
  options.ambient = 0.4;
  rendering::RenderOutput out;
  renderer.Render({config.X_RB, config.X_RB}, X_RC, K_big, options, &out);
  ColorImage image(K.width(), K.height());
  for (int v = 0; v < K.height(); ++v) {
    for (int u = 0; u < K.width(); ++u) {
      int r = 0, g = 0, b = 0;
      for (int dv = 0; dv < s; ++dv) {
        for (int du = 0; du < s; ++du) {
          const perception::Rgb c = out.color(u * s + du, v * s + dv);
          r += c.r;
          g += c.g;
          b += c.b;
        }
      }
      const int n = s * s;
      image.set(u, v, perception::Rgb{static_cast<std::uint8_t>((r + n / 2) / n), static_cast<std::uint8_t>((g + n / 2) / n),
                                      static_cast<std::uint8_t>((b + n / 2) / n)});
    }
  }
  return image;
}

HandEyeSimResult SimulateHandEyeCalibration(const HandEyeSimConfig& config) {
  config.board.Validate();
  const perception::CharucoBoardMeshes meshes = perception::BuildCharucoBoardMeshes(config.board, 0.0);
  const Eigen::Vector3d centre_R = config.X_RB * meshes.centre_B;
  const Eigen::Vector3d normal_R = config.X_RB.linear() * meshes.front_normal_B;
  // Start pose: above the board centre along its front normal, optical axis (z) towards it.
  Eigen::Isometry3d X_RC0 = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = -normal_R.normalized();
  X_RC0.linear() = RotationWithZAxis(z);
  X_RC0.translation() = centre_R - config.distance_m * z;
  RandomGenerator rng(config.seed);
  HandEyeSimResult result;
  std::vector<Eigen::Isometry3d> X_RE, X_CB;
  for (const Eigen::Isometry3d& X_RC : perception::HandEyeStrategyCameraPoses(X_RC0, centre_R, config.angle_rad)) {
    HandEyeSimSample sample;
    sample.X_RE = X_RC * config.X_EC.inverse();
    // What the robot reports: its kinematics with small errors.
    const Eigen::Vector3d dr(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    const Eigen::Vector3d dp(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    sample.X_RE.translation() += config.robot_sigma_m * dp;
    if (config.robot_sigma_rad > 0.0) {
      sample.X_RE.linear() = sample.X_RE.linear() *
                             Eigen::AngleAxisd(config.robot_sigma_rad * dr.norm(), dr.normalized()).toRotationMatrix();
    }
    sample.detection = perception::DetectCharucoBoard(RenderBoardImage(config, X_RC), config.board, config.K);
    if (sample.detection.ok) {
      X_RE.push_back(sample.X_RE);
      X_CB.push_back(sample.detection.X_CB);
    }
    result.samples.push_back(sample);
  }
  result.used = static_cast<int>(X_RE.size());
  if (result.used < 3) {
    throw std::runtime_error("SimulateHandEyeCalibration: the board was detected in only " + std::to_string(result.used) +
                             " of " + std::to_string(result.samples.size()) + " views");
  }
  for (perception::HandEyeMethod m : perception::AllHandEyeMethods()) {
    HandEyeMethodResult r;
    r.method = m;
    r.X_EC = perception::CalibrateHandEye(X_RE, X_CB, m);
    r.translation_error_m = perception::TranslationError(r.X_EC, config.X_EC);
    r.rotation_error_rad = perception::RotationError(r.X_EC, config.X_EC);
    result.methods.push_back(r);
  }
  return result;
}

}  // namespace tracepick::tracepen
