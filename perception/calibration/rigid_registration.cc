#include "tracepick/perception/calibration/rigid_registration.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace tracepick::perception {
namespace {

std::string Text(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

[[noreturn]] void Fail(const char* who, const std::string& what) {
  throw std::invalid_argument(std::string(who) + ": " + what);
}

// RMS distance of the points from their best-fit line: the second singular value of the centred
// points over sqrt(N).
double SpreadOffLine(const std::vector<Eigen::Vector3d>& p, int n) {
  Eigen::MatrixXd A(n, 3);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) mean += p[i];
  mean /= n;
  for (int i = 0; i < n; ++i) A.row(i) = (p[i] - mean).transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  return svd.singularValues()(1) / std::sqrt(static_cast<double>(n));
}

void CheckFrame(const char* who, const char* frame, const std::vector<Eigen::Vector3d>& p, double min_spacing_m,
                double min_spread_m) {
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    if (!p[i].allFinite()) Fail(who, std::string("pair ") + std::to_string(i) + ": p_" + frame + " = " + Text(p[i]) + " is not finite");
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if ((p[i] - p[j]).norm() < min_spacing_m) {
        Fail(who, std::string("pairs ") + std::to_string(i) + " and " + std::to_string(j) + " repeat the point p_" +
                      frame + " = " + Text(p[i]) + " (closer than " + std::to_string(min_spacing_m) + " m)");
      }
    }
  }
  const double spread = SpreadOffLine(p, n);
  if (!(spread > min_spread_m)) {
    Fail(who, std::string("the ") + std::to_string(n) + " points p_" + frame +
                  " are (nearly) collinear: RMS distance from their best line " + std::to_string(spread) +
                  " m <= " + std::to_string(min_spread_m) + " m, the rotation about that line is undetermined");
  }
}

// Workpiece frame U on three points (eq. 3.8-3.10): origin m1, x towards m2, m3 in the xy plane.
Eigen::Matrix3d WorkpieceAxes(const Eigen::Vector3d& m1, const Eigen::Vector3d& m2, const Eigen::Vector3d& m3) {
  const Eigen::Vector3d x = (m2 - m1).normalized();
  const Eigen::Vector3d y = ((m3 - m1) - (m3 - m1).dot(x) * x).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return R;
}

void FillResiduals(const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R, RigidFit* fit) {
  fit->residuals_m = TransferErrors(fit->X_RP, p_P, p_R);
  double sum = 0.0;
  for (double r : fit->residuals_m) sum += r * r;
  fit->rms_m = std::sqrt(sum / static_cast<double>(fit->residuals_m.size()));
}

void CheckCounts(const char* who, const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R) {
  if (p_P.size() != p_R.size()) {
    Fail(who, "got " + std::to_string(p_P.size()) + " tracker points p_P but " + std::to_string(p_R.size()) +
                  " robot points p_R");
  }
}

}  // namespace

void CheckPointPairs(const char* who, const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R,
                     double min_spacing_m, double min_spread_m) {
  CheckCounts(who, p_P, p_R);
  if (p_P.size() < 3) Fail(who, "needs at least 3 point pairs, got " + std::to_string(p_P.size()));
  CheckFrame(who, "P", p_P, min_spacing_m, min_spread_m);
  CheckFrame(who, "R", p_R, min_spacing_m, min_spread_m);
}

RigidFit FitThreePoint(const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R) {
  constexpr const char* kWho = "FitThreePoint";
  CheckCounts(kWho, p_P, p_R);
  if (p_P.size() < 3) Fail(kWho, "needs at least 3 point pairs, got " + std::to_string(p_P.size()));
  const std::vector<Eigen::Vector3d> P3(p_P.begin(), p_P.begin() + 3), R3(p_R.begin(), p_R.begin() + 3);
  CheckPointPairs(kWho, P3, R3);
  for (size_t i = 3; i < p_P.size(); ++i) {
    if (!p_P[i].allFinite() || !p_R[i].allFinite()) Fail(kWho, "pair " + std::to_string(i) + " is not finite");
  }
  const Eigen::Matrix3d R_RU = WorkpieceAxes(R3[0], R3[1], R3[2]);
  const Eigen::Matrix3d R_PU = WorkpieceAxes(P3[0], P3[1], P3[2]);
  RigidFit fit;
  fit.method = "three-point";
  fit.X_RP.linear() = R_RU * R_PU.transpose();  // eq. 3.21
  const Eigen::Vector3d c_P = (P3[0] + P3[1] + P3[2]) / 3.0, c_R = (R3[0] + R3[1] + R3[2]) / 3.0;
  fit.X_RP.translation() = c_R - fit.X_RP.linear() * c_P;  // eq. 3.25
  FillResiduals(p_P, p_R, &fit);
  return fit;
}

RigidFit FitLeastSquares(const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R) {
  CheckPointPairs("FitLeastSquares", p_P, p_R);
  const int n = static_cast<int>(p_P.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (int i = 0; i < n; ++i) {
    src.col(i) = p_P[i];
    dst.col(i) = p_R[i];
  }
  RigidFit fit;
  fit.method = "lstsq";
  fit.X_RP.matrix() = Eigen::umeyama(src, dst, /*with_scaling=*/false);
  FillResiduals(p_P, p_R, &fit);
  return fit;
}

std::vector<double> TransferErrors(const Eigen::Isometry3d& X_RP, const std::vector<Eigen::Vector3d>& p_P,
                                   const std::vector<Eigen::Vector3d>& p_R) {
  CheckCounts("TransferErrors", p_P, p_R);
  if (!X_RP.matrix().allFinite()) Fail("TransferErrors", "X_RP is not finite");
  std::vector<double> e(p_P.size());
  for (size_t i = 0; i < p_P.size(); ++i) {
    if (!p_P[i].allFinite() || !p_R[i].allFinite()) Fail("TransferErrors", "pair " + std::to_string(i) + " is not finite");
    e[i] = (X_RP * p_P[i] - p_R[i]).norm();
  }
  return e;
}

std::vector<double> LeaveOneOutErrors(const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R) {
  CheckCounts("LeaveOneOutErrors", p_P, p_R);
  if (p_P.size() < 4) Fail("LeaveOneOutErrors", "needs at least 4 point pairs, got " + std::to_string(p_P.size()));
  std::vector<double> e(p_P.size());
  for (size_t i = 0; i < p_P.size(); ++i) {
    std::vector<Eigen::Vector3d> P, R;
    for (size_t j = 0; j < p_P.size(); ++j) {
      if (j == i) continue;
      P.push_back(p_P[j]);
      R.push_back(p_R[j]);
    }
    e[i] = (FitLeastSquares(P, R).X_RP * p_P[i] - p_R[i]).norm();
  }
  return e;
}

double TranslationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a.linear().transpose() * b.linear())).angle();
}

}  // namespace tracepick::perception
