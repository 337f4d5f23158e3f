#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/kinematics/dh_parameters.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/ur_ik_result.h"

namespace tracepick::motion {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Options of UrKinematics::Solve*.
struct UrIkOptions {
  /// w in the seed distance sum_i w_i (q_i - seed_i)^2 that orders the solutions.
  Vector6d weights = Vector6d::Ones();
  /// FK-check every solution. Without it only solutions from near-singular branches (clamped
  /// asin/acos arguments, degenerate wrist) and calibrated ones are checked; debug builds
  /// (no NDEBUG) always check all.
  bool verify_all = false;
  /// Largest accepted FK error of a solution: position (m) and rotation angle (rad).
  double tolerance = 1e-9;
  /// Fixed-point and Newton steps per solution on a calibrated model.
  int max_refine_iterations = 30;
};

/// Kinematics of a UR arm from its DH parameters, in the controller's base frame B (DH frame
/// 0; in models/ur10/ur10.urdf that is base_link) to the flange E (tool0, DH frame 6).
///
/// Analytic IK (after K. Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/
/// UR-10 Arms", 2013, as in ur_kinematics/ur_kin.cpp), up to 8 branches: shoulder (2 theta1) x
/// wrist (+-theta5) x elbow (+-theta3). It is exact for the nominal model and handles:
///   - wrist singularity (sin theta5 ~ 0, wrist-3 axis parallel to the shoulder, elbow and
///     wrist-1 axes): theta6 is taken from the seed and joints 2-4 absorb the rest; when the
///     seed's theta6 leaves the elbow out of reach, the nearest theta6 that reaches is used;
///   - shoulder singularity (wrist centre at distance d4 from the base axis, the two theta1
///     roots meet) and the stretched or folded elbow (|cos theta3| = 1): asin/acos arguments
///     within 1e-9 of +-1 are clamped, and those solutions are FK-checked;
///   - exactly axis-aligned targets (tool z straight down), which need no special case here.
/// theta5 and theta3 come from atan2 of well-conditioned terms, never from a bare acos.
///
/// Joint-limit mapping: each joint angle has the representations q + 2 pi k; per branch the
/// one within the limits nearest to the seed is returned (per joint; the weighted distance is
/// separable, so that is the nearest in-limit variant of the branch). A branch without an
/// in-limit representation is dropped. EnumerateRepresentations() lists all variants.
///
/// Calibration: the analytic solution is exact only for the nominal model. With non-zero DH
/// deltas each nominal branch is moved onto the calibrated model: a fixed point on the nominal
/// target (solve the same branch for X' = X_target X_cal(q)^-1 X_nom(q), ~3 steps, the branch
/// is kept), finished by Gauss-Newton on the calibrated FK; every refined solution is FK-checked
/// and branches that do not converge are dropped. Cost ~10-20 us instead of ~1 us. With 1-2 mm
/// deltas the original configuration comes back for ~99.9% of random configurations; the misses
/// lie within ~0.01-0.1 rad of a singularity, where the calibrated branches split differently
/// from the nominal ones (every returned solution is still exact).
///
/// Solving allocates nothing; one object may be used from several threads.
class UrKinematics {
 public:
  /// std::logic_error when a parameter is not finite or the nominal model is not a UR
  /// structure (alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), a1 = a4 = a5 = a6 = 0, d2 = d3 = 0,
  /// a2, a3, d4 non-zero), which the analytic solution assumes.
  explicit UrKinematics(const DhParameters& dh = DhParameters::Ur10());

  const DhParameters& dh() const { return dh_; }

  /// X_BE(q), with the calibration deltas.
  Eigen::Isometry3d CalcFlangePose(const Vector6d& q) const;
  /// Geometric Jacobian of E in B, expressed in B, angular rows on top: [w_BE; v_BEo] = J q̇.
  Matrix6d CalcFlangeJacobian(const Vector6d& q) const;

  /// All IK solutions for the flange pose X_BE within `limits` (6 joints), nearest to `seed`
  /// first. std::logic_error when the seed is not finite or `limits` has not 6 joints.
  UrIkResult SolveFlange(const Eigen::Isometry3d& X_BE, const Vector6d& seed, const JointLimits& limits,
                         const UrIkOptions& options = UrIkOptions()) const;
  /// The same for a tool frame T fixed to the flange at X_ET (e.g. tcp, tcp_s, tcp_c from
  /// RobotModel::CalcFixedPose("tool0", ...)): solves for X_BE = X_BT X_ET^-1.
  UrIkResult SolveTool(const Eigen::Isometry3d& X_BT, const Eigen::Isometry3d& X_ET, const Vector6d& seed,
                       const JointLimits& limits, const UrIkOptions& options = UrIkOptions()) const;

  /// Every q + 2 pi k (per joint) within `limits`: up to 2^6 variants for +-2 pi limits.
  /// std::logic_error for unbounded limits or a wrong size; empty when some joint has none.
  static std::vector<Vector6d> EnumerateRepresentations(const Vector6d& q, const JointLimits& limits);

 private:
  struct Link {
    double a, d, cos_alpha, sin_alpha, theta_offset;
  };
  struct Candidate {
    Vector6d q;
    int configuration;
    bool wrist_singular;
    bool near_singular;  // a clamped argument or a degenerate wrist: worth an FK check
  };
  // Which nominal solutions SolveNominal FK-checks.
  enum class CheckMode { kNone, kNearSingular, kAll };
  // How far beyond +-1 asin/acos arguments are clamped, and whether clamped elbow branches
  // start apart (for the calibrated refinement).
  struct Clamping {
    double tolerance;
    bool separate_elbows;
  };

  static void Forward(const std::array<Link, 6>& links, const Vector6d& q, Eigen::Matrix3d* R, Eigen::Vector3d* p);
  static void Jacobian(const std::array<Link, 6>& links, const Vector6d& q, Matrix6d* J);
  // The two theta1 roots for the wrist-2 centre p5; false when it is inside the d4 cylinder.
  bool ShoulderAngles(const Eigen::Vector3d& p5, double tolerance, double theta1[2], bool* clamped) const;
  // Joints 2-6 for one theta1 (and its sine, cosine) and wrist sign, for the elbow branches in
  // elbow_mask (bit k: theta3 >= 0 for k = 0, <= 0 for k = 1); returns how many it wrote to out.
  int SolveArm(const Eigen::Matrix3d& R, const Eigen::Vector3d& p5, double theta1, double s1, double c1, int wrist,
               int elbow_mask, double q6_if_singular, const Clamping& clamping, Candidate* out) const;
  // The nominal analytic solutions; returns their number and sets *failure when there is none.
  int SolveNominal(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, double q6_if_singular, CheckMode check,
                   double tolerance, std::array<Candidate, 8>* out, UrIkStatus* failure) const;
  // One branch of the nominal solution (generous clamping), for the refinement.
  bool SolveBranch(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, int configuration, double q6_if_singular,
                   Candidate* out) const;
  // Moves a nominal solution onto the calibrated model; false when it does not reach the tolerance.
  bool Refine(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const UrIkOptions& options, Candidate* c) const;

  DhParameters dh_;
  std::array<Link, 6> nominal_;
  std::array<Link, 6> calibrated_;
  bool has_calibration_;
};

}  // namespace tracepick::motion
