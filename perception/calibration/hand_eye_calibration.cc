#include "tracepick/perception/calibration/hand_eye_calibration.h"

#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "tracepick/perception/camera_projection.h"

namespace tracepick::perception {
namespace {

cv::Mat ToCvRotation(const Eigen::Matrix3d& R) {
  cv::Mat m(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = R(r, c);
  return m;
}

cv::Mat ToCvVector(const Eigen::Vector3d& t) { return (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z()); }

}  // namespace

const char* HandEyeMethodName(HandEyeMethod method) {
  switch (method) {
    case HandEyeMethod::kTsai: return "tsai";
    case HandEyeMethod::kPark: return "park";
    case HandEyeMethod::kHoraud: return "horaud";
    case HandEyeMethod::kAndreff: return "andreff";
    case HandEyeMethod::kDaniilidis: return "daniilidis";
  }
  return "?";
}

HandEyeMethod ParseHandEyeMethod(const std::string& name) {
  for (HandEyeMethod m : AllHandEyeMethods()) {
    if (name == HandEyeMethodName(m)) return m;
  }
  throw std::invalid_argument("unknown hand-eye method '" + name +
                              "' (expected tsai, park, horaud, andreff or daniilidis)");
}

std::vector<HandEyeMethod> AllHandEyeMethods() {
  return {HandEyeMethod::kTsai, HandEyeMethod::kPark, HandEyeMethod::kHoraud, HandEyeMethod::kAndreff,
          HandEyeMethod::kDaniilidis};
}

Eigen::Isometry3d CalibrateHandEye(const std::vector<Eigen::Isometry3d>& X_RE, const std::vector<Eigen::Isometry3d>& X_CB,
                                   HandEyeMethod method) {
  if (X_RE.size() != X_CB.size()) {
    throw std::invalid_argument("CalibrateHandEye: " + std::to_string(X_RE.size()) + " flange poses but " +
                                std::to_string(X_CB.size()) + " board poses");
  }
  if (X_RE.size() < 3) {
    throw std::invalid_argument("CalibrateHandEye: needs at least 3 samples (12-15 recommended), got " +
                                std::to_string(X_RE.size()));
  }
  std::vector<cv::Mat> R_gripper2base, t_gripper2base, R_target2cam, t_target2cam;
  for (size_t i = 0; i < X_RE.size(); ++i) {
    const std::string name = "sample " + std::to_string(i);
    CheckRigidTransform("CalibrateHandEye", (name + " X_RE").c_str(), X_RE[i]);
    CheckRigidTransform("CalibrateHandEye", (name + " X_CB").c_str(), X_CB[i]);
    R_gripper2base.push_back(ToCvRotation(X_RE[i].linear()));
    t_gripper2base.push_back(ToCvVector(X_RE[i].translation()));
    R_target2cam.push_back(ToCvRotation(X_CB[i].linear()));
    t_target2cam.push_back(ToCvVector(X_CB[i].translation()));
  }
  cv::Mat R, t;
  cv::calibrateHandEye(R_gripper2base, t_gripper2base, R_target2cam, t_target2cam, R, t,
                       static_cast<cv::HandEyeCalibrationMethod>(static_cast<int>(method)));
  Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X_EC.linear()(r, c) = R.at<double>(r, c);
    X_EC.translation()(r) = t.at<double>(r, 0);
  }
  try {
    CheckRigidTransform("CalibrateHandEye", HandEyeMethodName(method), X_EC);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("CalibrateHandEye: cv::calibrateHandEye returned a bad X_EC: ") + e.what());
  }
  return X_EC;
}

std::vector<Eigen::Isometry3d> HandEyeStrategyCameraPoses(const Eigen::Isometry3d& X_RC0, const Eigen::Vector3d& p_R_pivot,
                                                          double angle) {
  const std::vector<Eigen::Vector3d> axes_C = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                               {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  std::vector<Eigen::Isometry3d> poses = {X_RC0};
  const double range = (p_R_pivot - X_RC0.translation()).norm();
  for (const Eigen::Vector3d& a_C : axes_C) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d a_R = X_RC0.linear() * a_C.normalized();
      const Eigen::Isometry3d pivot =
          Eigen::Translation3d(p_R_pivot) * Eigen::AngleAxisd(sign * angle, a_R) * Eigen::Translation3d(-p_R_pivot);
      Eigen::Isometry3d X_RC = pivot * X_RC0;
      // Step along the optical axis by -10 %, 0, +10 % of the range in turn: motions that all
      // rotate about one fixed point make Andreff's joint linear system rank-deficient in the
      // translation (found in simulation: 0.46 m error on exact data).
      const int k = static_cast<int>(poses.size()) % 3;
      X_RC.translation() += 0.1 * range * (k - 1) * X_RC.linear().col(2);
      poses.push_back(X_RC);
    }
  }
  return poses;
}

}  // namespace tracepick::perception
