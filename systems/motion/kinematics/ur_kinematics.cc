#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tracepick::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// asin/acos arguments up to this far beyond +-1 are rounding at a singularity: clamped.
constexpr double kClampTolerance = 1e-9;
// For a calibrated model the nominal solution is only a start for the refinement: a
// calibrated target just beyond a nominal boundary (shoulder cylinder, elbow reach) still gets
// one, and a clamped elbow is moved this far off the singular theta3 so each elbow branch
// starts on its own side.
constexpr double kRefinementClampTolerance = 0.1;
constexpr double kRefinementElbowOffset = 1e-3;
// The refinement's fixed point hands over to Gauss-Newton below this error (m, rad), and
// Gauss-Newton gives up on a branch after this many steps.
constexpr double kRefinementHandover = 1e-6;
constexpr int kRefinementNewtonSteps = 8;
// |sin theta5| below this is the wrist singularity. Fixing theta6 there moves the pose by at
// most pi times this, far inside the 1e-9 tolerance; above it atan2 gives theta6 reliably.
constexpr double kWristSingularTolerance = 1e-12;
// Slack for joint values at a limit (rounding): clamped onto the limit.
constexpr double kLimitSlack = 1e-12;
// Two solutions closer than this (rad, every joint) are one.
constexpr double kDuplicateTolerance = 1e-9;

#ifdef NDEBUG
constexpr bool kAlwaysVerify = false;
#else
constexpr bool kAlwaysVerify = true;
#endif

// Rotation error as an angle (exact for small angles): |R1 - R2|_F / sqrt(2).
double RotationError(const Eigen::Matrix3d& R1, const Eigen::Matrix3d& R2) { return (R1 - R2).norm() / std::sqrt(2.0); }

// round(x) and ceil(x) without a libm call (this runs 48 times per solve); exact for |x| < 2^52,
// and the joint values here are far smaller.
inline double Round(double x) {
  if (!(std::abs(x) < 1e15)) return std::round(x);
  const double t = static_cast<double>(static_cast<long long>(x));  // truncates towards 0
  const double f = x - t;
  return f >= 0.5 ? t + 1.0 : (f <= -0.5 ? t - 1.0 : t);
}

inline double Ceil(double x) {
  if (!(std::abs(x) < 1e15)) return std::ceil(x);
  const double t = static_cast<double>(static_cast<long long>(x));
  return t < x ? t + 1.0 : t;
}

// Picks the representation q + 2 pi k within [lo, hi] nearest to the seed; false if none.
bool MapJoint(double q, double seed, double lo, double hi, double* out) {
  double v = q + kTwoPi * Round((seed - q) / kTwoPi);
  if (v < lo - kLimitSlack) {
    v += kTwoPi * Ceil((lo - kLimitSlack - v) / kTwoPi);
  } else if (v > hi + kLimitSlack) {
    v -= kTwoPi * Ceil((v - hi - kLimitSlack) / kTwoPi);
  }
  if (!(v >= lo - kLimitSlack && v <= hi + kLimitSlack)) return false;
  *out = std::clamp(v, lo, hi);
  return true;
}

void CheckLimits(const JointLimits& limits) {
  if (limits.size() != 6) {
    throw std::logic_error("UrKinematics: the joint limits '" + limits.name() + "' have " +
                           std::to_string(limits.size()) + " joints, a UR arm has 6");
  }
}

}  // namespace

UrKinematics::UrKinematics(const DhParameters& dh) : dh_(dh), has_calibration_(dh.has_calibration()) {
  const std::string where = "UrKinematics('" + dh.name + "')";
  for (int i = 0; i < 6; ++i) {
    for (double value : {dh.a[i], dh.d[i], dh.alpha[i], dh.delta_a[i], dh.delta_d[i], dh.delta_theta[i],
                         dh.delta_alpha[i]}) {
      if (!std::isfinite(value)) throw std::logic_error(where + ": DH parameters of joint " + std::to_string(i + 1) + " are not finite");
    }
  }
  const double expected_alpha[6] = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};
  bool ur_structure = dh.a[0] == 0.0 && dh.a[3] == 0.0 && dh.a[4] == 0.0 && dh.a[5] == 0.0 && dh.d[1] == 0.0 &&
                      dh.d[2] == 0.0 && dh.a[1] != 0.0 && dh.a[2] != 0.0 && dh.d[3] != 0.0;
  for (int i = 0; i < 6; ++i) ur_structure = ur_structure && std::abs(dh.alpha[i] - expected_alpha[i]) < 1e-12;
  if (!ur_structure) {
    throw std::logic_error(where + ": the nominal DH parameters are not a UR arm's (alpha = (pi/2, 0, 0, pi/2, -pi/2, "
                                   "0), a1 = a4 = a5 = a6 = 0, d2 = d3 = 0, a2, a3, d4 non-zero); the analytic IK needs them");
  }
  for (int i = 0; i < 6; ++i) {
    nominal_[i] = Link{dh.a[i], dh.d[i], std::cos(dh.alpha[i]), std::sin(dh.alpha[i]), 0.0};
    const double alpha = dh.alpha[i] + dh.delta_alpha[i];
    calibrated_[i] = Link{dh.a[i] + dh.delta_a[i], dh.d[i] + dh.delta_d[i], std::cos(alpha), std::sin(alpha),
                          dh.delta_theta[i]};
  }
  // cos(pi/2) is 6e-17, not 0: make the nominal model's zeros exact, as the analytic IK assumes.
  for (Link& link : nominal_) {
    if (std::abs(link.cos_alpha) < 1e-15) link.cos_alpha = 0.0;
  }
}

namespace {

// Moves the frame (axes c0, c1, c2, origin p) from DH frame i-1 to frame i:
// A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), applied per column.
template <typename Link>
[[gnu::always_inline]] inline void StepDhFrame(const Link& l, double q, Eigen::Vector3d& c0, Eigen::Vector3d& c1,
                                               Eigen::Vector3d& c2, Eigen::Vector3d& p) {
  const double theta = q + l.theta_offset;
  const double ct = std::cos(theta), st = std::sin(theta);
  const Eigen::Vector3d u = ct * c0 + st * c1;
  const Eigen::Vector3d w = ct * c1 - st * c0;
  p += l.a * u + l.d * c2;
  c0 = u;
  c1 = l.cos_alpha * w + l.sin_alpha * c2;
  c2 = l.cos_alpha * c2 - l.sin_alpha * w;
}

}  // namespace

void UrKinematics::Forward(const std::array<Link, 6>& links, const Vector6d& q, Eigen::Matrix3d* R_out,
                           Eigen::Vector3d* p_out) {
  Eigen::Vector3d c0 = Eigen::Vector3d::UnitX(), c1 = Eigen::Vector3d::UnitY(), c2 = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < 6; ++i) StepDhFrame(links[i], q[i], c0, c1, c2, p);
  R_out->col(0) = c0;
  R_out->col(1) = c1;
  R_out->col(2) = c2;
  *p_out = p;
}

void UrKinematics::Jacobian(const std::array<Link, 6>& links, const Vector6d& q, Matrix6d* J) {
  Eigen::Vector3d c0 = Eigen::Vector3d::UnitX(), c1 = Eigen::Vector3d::UnitY(), c2 = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 6> origins;
  for (int i = 0; i < 6; ++i) {
    // Joint i turns about z of DH frame i-1, through its origin.
    J->col(i).head<3>() = c2;
    origins[i] = p;
    StepDhFrame(links[i], q[i], c0, c1, c2, p);
  }
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d axis = J->col(i).head<3>();
    J->col(i).tail<3>() = axis.cross(p - origins[i]);
  }
}

Eigen::Isometry3d UrKinematics::CalcFlangePose(const Vector6d& q) const {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  Forward(calibrated_, q, &R, &p);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Matrix6d UrKinematics::CalcFlangeJacobian(const Vector6d& q) const {
  Matrix6d J;
  Jacobian(calibrated_, q, &J);
  return J;
}

bool UrKinematics::ShoulderAngles(const Eigen::Vector3d& p5, double tolerance, double theta1[2], bool* clamped) const {
  // The wrist-2 centre p5 lies at d4 along the shoulder axis z1 = (s1, -c1, 0):
  // p5x s1 - p5y c1 = d4, i.e. r sin(theta1 - phi) = d4.
  const double ratio = nominal_[3].d / std::sqrt(p5.x() * p5.x() + p5.y() * p5.y());  // +-inf on the axis
  if (!(std::abs(ratio) <= 1.0 + tolerance)) return false;
  *clamped = std::abs(ratio) > 1.0;
  const double phi = std::atan2(p5.y(), p5.x());
  const double asin_ratio = std::asin(std::clamp(ratio, -1.0, 1.0));
  theta1[0] = phi + asin_ratio;
  theta1[1] = phi + kPi - asin_ratio;
  return true;
}

int UrKinematics::SolveArm(const Eigen::Matrix3d& R, const Eigen::Vector3d& p5, double theta1, double s1, double c1,
                           int wrist, int elbow_mask, double q6_if_singular, const Clamping& clamping,
                           Candidate* out) const {
  const double d1 = nominal_[0].d, a2 = nominal_[1].a, a3 = nominal_[2].a, d5 = nominal_[4].d;
  const Eigen::Vector3d x6 = R.col(0), y6 = R.col(1), z6 = R.col(2);

  // In frame 6, z1 = (s5 c6, -s5 s6, c5): c5 = z6.z1 and |s5| = |(x6.z1, y6.z1)|, so theta5
  // comes from atan2 (no acos near c5 = +-1).
  const double c5 = z6.x() * s1 - z6.y() * c1;
  const double X = x6.x() * s1 - x6.y() * c1;
  const double Y = y6.x() * s1 - y6.y() * c1;
  const double s5_abs = std::sqrt(X * X + Y * Y);  // (hypot is 5x slower; no overflow here)
  const bool wrist_singular = s5_abs < kWristSingularTolerance;
  const double s5 = wrist == 0 ? s5_abs : -s5_abs;
  const double theta5 = std::atan2(s5, c5);

  // Joints 2-4 form a planar arm in frame 1 (axes x1 = (c1, s1, 0) and the base z). In it the
  // wrist-1 centre is p4 = p5 + d5 y5 with y5 = s6 x6 + c6 y6, and x4 = c5 x5 - s5 z6 with
  // x5 = c6 x6 - s6 y6 (T04 = T06 A6^-1 A5^-1 written out).
  const double P0x = c1 * p5.x() + s1 * p5.y(), P0y = p5.z() - d1;
  const double Xx = c1 * x6.x() + s1 * x6.y(), Xy = x6.z();
  const double Yx = c1 * y6.x() + s1 * y6.y(), Yy = y6.z();
  const double Zx = c1 * z6.x() + s1 * z6.y(), Zy = z6.z();
  auto cos3 = [&](double px, double py) { return (px * px + py * py - a2 * a2 - a3 * a3) / (2.0 * a2 * a3); };

  double theta6, s6, c6;
  if (!wrist_singular) {
    c6 = X / s5;
    s6 = -Y / s5;
    theta6 = std::atan2(s6, c6);
  } else {
    theta6 = q6_if_singular;
    s6 = std::sin(theta6);
    c6 = std::cos(theta6);
  }
  double px = P0x + d5 * (s6 * Xx + c6 * Yx);
  double py = P0y + d5 * (s6 * Xy + c6 * Yy);
  double c3 = cos3(px, py);
  if (wrist_singular && !(std::abs(c3) <= 1.0 + clamping.tolerance)) {
    // Self-motion: as theta6 turns, p4 circles p5 with radius d5 in the arm plane. The seed's
    // theta6 leaves the elbow out of reach: take the theta6 nearest to it that puts p4 just
    // inside the reach (|p4| = target): A cos(theta6 - psi) = k.
    const double target = c3 > 0.0 ? std::abs(a2 + a3) - 1e-9 : std::abs(a2 - a3) + 1e-9;
    const double As = P0x * Xx + P0y * Xy, Ac = P0x * Yx + P0y * Yy;
    const double A = std::hypot(As, Ac);
    const double k = (target * target - P0x * P0x - P0y * P0y - d5 * d5) / (2.0 * d5);
    if (!(A > 0.0) || std::abs(k) > A) return 0;
    const double psi = std::atan2(As, Ac), delta = std::acos(k / A);
    theta6 = psi + delta;
    if (std::abs(std::remainder(psi - delta - q6_if_singular, kTwoPi)) <
        std::abs(std::remainder(theta6 - q6_if_singular, kTwoPi))) {
      theta6 = psi - delta;
    }
    s6 = std::sin(theta6);
    c6 = std::cos(theta6);
    px = P0x + d5 * (s6 * Xx + c6 * Yx);
    py = P0y + d5 * (s6 * Xy + c6 * Yy);
    c3 = cos3(px, py);
  }
  if (!(std::abs(c3) <= 1.0 + clamping.tolerance)) return 0;
  const double theta234 = std::atan2(c5 * (c6 * Xy - s6 * Yy) - s5 * Zy, c5 * (c6 * Xx - s6 * Yx) - s5 * Zx);

  const bool elbow_clamped = std::abs(c3) > 1.0;
  double c3c = std::clamp(c3, -1.0, 1.0);
  double s3 = std::sqrt(std::max(0.0, 1.0 - c3c * c3c));
  double theta3 = std::atan2(s3, c3c);
  if (clamping.separate_elbows && elbow_clamped) {
    theta3 = std::clamp(theta3, kRefinementElbowOffset, kPi - kRefinementElbowOffset);
    s3 = std::sin(theta3);
    c3c = std::cos(theta3);
  }
  // (px, py) = Rot(theta2) (a2 + a3 c3, a3 s3); the elbow branches are +-theta3.
  const double gamma = std::atan2(py, px);
  const double beta = std::atan2(a3 * s3, a2 + a3 * c3c);
  int n = 0;
  for (int k = 0; k < 2; ++k) {
    if (((elbow_mask >> k) & 1) == 0) continue;
    const double t3 = k == 0 ? theta3 : -theta3;
    const double t2 = k == 0 ? gamma - beta : gamma + beta;
    Candidate& c = out[n++];
    c.q << theta1, t2, t3, theta234 - t2 - t3, theta5, theta6;
    c.configuration = k << 2;
    c.wrist_singular = wrist_singular;
    c.near_singular = wrist_singular || elbow_clamped;
  }
  return n;
}

int UrKinematics::SolveNominal(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, double q6_if_singular,
                               CheckMode check, double tolerance, std::array<Candidate, 8>* out,
                               UrIkStatus* failure) const {
  // Calibrated models check after refinement; their nominal solutions are only starts.
  const Clamping clamping = check == CheckMode::kNone ? Clamping{kRefinementClampTolerance, true}
                                                      : Clamping{kClampTolerance, false};
  const Eigen::Vector3d p5 = p - nominal_[5].d * R.col(2);
  double theta1[2];
  bool shoulder_clamped = false;
  if (!ShoulderAngles(p5, clamping.tolerance, theta1, &shoulder_clamped)) {
    *failure = UrIkStatus::kTooCloseToBaseAxis;
    return 0;
  }
  int n = 0;
  for (int i = 0; i < 2; ++i) {
    const double s1 = std::sin(theta1[i]), c1 = std::cos(theta1[i]);
    for (int j = 0; j < 2; ++j) {
      Candidate arm[2];
      const int m = SolveArm(R, p5, theta1[i], s1, c1, j, 0b11, q6_if_singular, clamping, arm);
      for (int a = 0; a < m; ++a) {
        Candidate& c = arm[a];
        c.configuration |= i | (j << 1);
        c.near_singular = c.near_singular || shoulder_clamped;
        if (check == CheckMode::kAll || (check == CheckMode::kNearSingular && c.near_singular)) {
          // A clamped branch is a target just beyond a boundary: keep it only if it reaches.
          Eigen::Matrix3d R_fk;
          Eigen::Vector3d p_fk;
          Forward(nominal_, c.q, &R_fk, &p_fk);
          if ((p_fk - p).norm() > tolerance || RotationError(R_fk, R) > tolerance) continue;
        }
        (*out)[n++] = c;
      }
    }
  }
  if (n == 0) *failure = UrIkStatus::kOutOfReach;
  return n;
}

bool UrKinematics::SolveBranch(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, int configuration,
                               double q6_if_singular, Candidate* out) const {
  const Clamping clamping{kRefinementClampTolerance, true};
  const Eigen::Vector3d p5 = p - nominal_[5].d * R.col(2);
  double theta1[2];
  bool shoulder_clamped = false;
  if (!ShoulderAngles(p5, clamping.tolerance, theta1, &shoulder_clamped)) return false;
  const int elbow = (configuration >> 2) & 1;
  const double t1 = theta1[configuration & 1];
  if (SolveArm(R, p5, t1, std::sin(t1), std::cos(t1), (configuration >> 1) & 1, 1 << elbow, q6_if_singular, clamping,
               out) != 1) {
    return false;
  }
  out->configuration = configuration;
  return true;
}

bool UrKinematics::Refine(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const UrIkOptions& options,
                          Candidate* c) const {
  const double converged = 1e-2 * options.tolerance;
  Eigen::Matrix3d R_cal, R_nom;
  Eigen::Vector3d p_cal, p_nom;
  // Fixed point on the nominal model's target, which keeps the branch: aim the nominal IK at
  // X' = X_target X_cal(q)^-1 X_nom(q) until X_cal(q) = X_target. Each step shrinks the error by
  // about the size of the calibration deltas (mm, mrad); it slows down next to a singularity.
  double previous = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < options.max_refine_iterations; ++iteration) {
    Forward(calibrated_, c->q, &R_cal, &p_cal);
    const double error = std::max((p_cal - p).norm(), RotationError(R_cal, R));
    if (!std::isfinite(error)) return false;
    if (error < converged) return true;
    // Close enough for Newton's quadratic convergence, or slow (near a singularity).
    if (error < kRefinementHandover || error > 0.3 * previous) break;
    previous = error;
    Forward(nominal_, c->q, &R_nom, &p_nom);
    const Eigen::Matrix3d R_correction = R * R_cal.transpose();
    Candidate next;
    if (!SolveBranch(R_correction * R_nom, R_correction * (p_nom - p_cal) + p, c->configuration, c->q[5], &next)) break;
    c->q = next.q;
    c->wrist_singular = next.wrist_singular;
  }
  // Gauss-Newton on the calibrated FK (with step halving) finishes the branch: quadratic near a
  // solution. A branch that does not exist on the calibrated model makes no such progress and
  // is dropped after a few steps.
  auto residual = [&](const Vector6d& q, Vector6d* e) {
    Forward(calibrated_, q, &R_cal, &p_cal);
    const Eigen::AngleAxisd rotation(R * R_cal.transpose());
    *e << rotation.angle() * rotation.axis(), p - p_cal;
    return e->allFinite() ? e->cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
  };
  Matrix6d J;
  Vector6d e, e_trial;
  double error = residual(c->q, &e);
  for (int iteration = 0; iteration < kRefinementNewtonSteps && error >= converged; ++iteration) {
    Jacobian(calibrated_, c->q, &J);
    const Vector6d step = (J.transpose() * J + 1e-14 * Matrix6d::Identity()).ldlt().solve(J.transpose() * e);
    double scale = 1.0, trial = std::numeric_limits<double>::infinity();
    Vector6d q_trial;
    for (int halving = 0; halving < 8; ++halving, scale *= 0.5) {
      q_trial = c->q + scale * step;
      trial = residual(q_trial, &e_trial);
      if (trial < error) break;
    }
    if (!(trial < error)) break;
    c->q = q_trial;
    e = e_trial;
    error = trial;
  }
  Forward(calibrated_, c->q, &R_cal, &p_cal);
  return (p_cal - p).norm() <= options.tolerance && RotationError(R_cal, R) <= options.tolerance;
}

UrIkResult UrKinematics::SolveFlange(const Eigen::Isometry3d& X_BE, const Vector6d& seed, const JointLimits& limits,
                                     const UrIkOptions& options) const {
  CheckLimits(limits);
  if (!seed.allFinite()) throw std::logic_error("UrKinematics::SolveFlange: the seed is not finite");
  if (!options.weights.allFinite() || (options.weights.array() < 0.0).any()) {
    throw std::logic_error("UrKinematics::SolveFlange: the distance weights must be finite and >= 0");
  }
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance) || options.max_refine_iterations < 0) {
    throw std::logic_error("UrKinematics::SolveFlange: the tolerance must be positive and finite and "
                           "max_refine_iterations >= 0");
  }
  UrIkResult result;
  const Eigen::Matrix3d R = X_BE.linear();
  const Eigen::Vector3d p = X_BE.translation();
  if (!R.allFinite() || !p.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() < 0.0) {
    result.status_ = UrIkStatus::kInvalidTarget;
    return result;
  }

  std::array<Candidate, 8> candidates;
  UrIkStatus failure = UrIkStatus::kSolved;
  // Calibrated solutions are all checked after refinement instead.
  const CheckMode check = has_calibration_                          ? CheckMode::kNone
                          : (kAlwaysVerify || options.verify_all) ? CheckMode::kAll
                                                                  : CheckMode::kNearSingular;
  int n = SolveNominal(R, p, seed[5], check, options.tolerance, &candidates, &failure);
  result.num_candidates_ = n;
  if (n == 0) {
    result.status_ = failure;
    return result;
  }
  if (has_calibration_) {
    int kept = 0;
    for (int i = 0; i < n; ++i) {
      if (Refine(R, p, options, &candidates[i])) candidates[kept++] = candidates[i];
    }
    if (kept == 0) {
      result.status_ = UrIkStatus::kNotConverged;
      return result;
    }
    n = kept;
  }

  const Eigen::VectorXd& lower = limits.lower();
  const Eigen::VectorXd& upper = limits.upper();
  for (int i = 0; i < n; ++i) {
    UrIkSolution solution;
    bool inside = true;
    for (int j = 0; j < 6 && inside; ++j) inside = MapJoint(candidates[i].q[j], seed[j], lower[j], upper[j], &solution.q[j]);
    if (!inside) continue;
    bool duplicate = false;
    for (int k = 0; k < result.size_ && !duplicate; ++k) {
      duplicate = (result.solutions_[k].q - solution.q).cwiseAbs().maxCoeff() < kDuplicateTolerance;
    }
    if (duplicate) continue;
    solution.configuration = candidates[i].configuration;
    solution.wrist_singular = candidates[i].wrist_singular;
    solution.distance = (options.weights.array() * (solution.q - seed).array().square()).sum();
    // Insertion sort: at most 8 entries.
    int k = result.size_++;
    while (k > 0 && result.solutions_[k - 1].distance > solution.distance) {
      result.solutions_[k] = result.solutions_[k - 1];
      --k;
    }
    result.solutions_[k] = solution;
  }
  result.status_ = result.size_ > 0 ? UrIkStatus::kSolved : UrIkStatus::kOutsideJointLimits;
  return result;
}

UrIkResult UrKinematics::SolveTool(const Eigen::Isometry3d& X_BT, const Eigen::Isometry3d& X_ET, const Vector6d& seed,
                                   const JointLimits& limits, const UrIkOptions& options) const {
  if (!X_ET.matrix().allFinite()) throw std::logic_error("UrKinematics::SolveTool: the tool offset X_ET is not finite");
  return SolveFlange(X_BT * X_ET.inverse(Eigen::Isometry), seed, limits, options);
}

std::vector<Vector6d> UrKinematics::EnumerateRepresentations(const Vector6d& q, const JointLimits& limits) {
  CheckLimits(limits);
  std::array<std::vector<double>, 6> values;
  for (int j = 0; j < 6; ++j) {
    const double lo = limits.lower()[j], hi = limits.upper()[j];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      throw std::logic_error("UrKinematics::EnumerateRepresentations: joint " + std::to_string(j) + " (" +
                             limits.joint_names()[j] + ") of '" + limits.name() + "' is unbounded");
    }
    double v;
    if (!MapJoint(q[j], lo, lo, hi, &v)) return {};
    for (; v <= hi + kLimitSlack; v += kTwoPi) values[j].push_back(std::min(v, hi));
  }
  std::vector<Vector6d> out;
  Vector6d current;
  // Odometer over the per-joint choices.
  std::array<size_t, 6> index{};
  while (true) {
    for (int j = 0; j < 6; ++j) current[j] = values[j][index[j]];
    out.push_back(current);
    int j = 5;
    while (j >= 0 && ++index[j] == values[j].size()) index[j--] = 0;
    if (j < 0) break;
  }
  return out;
}

}  // namespace tracepick::motion
