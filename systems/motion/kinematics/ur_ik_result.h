#pragma once

#include <array>

#include <Eigen/Core>

namespace tracepick::motion {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Why UrKinematics found no solution (or kSolved).
enum class UrIkStatus {
  kSolved,
  kInvalidTarget,        ///< the pose has NaN/inf entries or a rotation that is not orthonormal
  kTooCloseToBaseAxis,   ///< wrist centre within d4 of the base axis (shoulder-singularity cylinder)
  kOutOfReach,           ///< wrist centre too far from (or too close to) the shoulder for the elbow
  kOutsideJointLimits,   ///< analytic solutions exist, none within the joint limits
  kNotConverged,         ///< calibrated model: no refined solution reached the tolerance
};

/// "solved", "invalid target", ... (short name).
const char* to_string(UrIkStatus status);

/// One joint solution of the UR analytic IK.
struct UrIkSolution {
  Vector6d q = Vector6d::Zero();
  /// The analytic branch: bit 0 shoulder (second theta1 root), bit 1 wrist (sin theta5 < 0),
  /// bit 2 elbow (sin theta3 < 0). Branches that coincide at a singularity are returned once.
  int configuration = 0;
  double distance = 0.0;        ///< weighted squared joint distance to the seed
  bool wrist_singular = false;  ///< sin theta5 ~ 0: theta6 was taken from the seed
};

/// Up to 8 solutions, nearest to the seed first, or none and the reason. Holds no heap memory,
/// so solving allocates nothing.
class UrIkResult {
 public:
  static constexpr int kMaxSolutions = 8;

  bool ok() const { return size_ > 0; }
  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  UrIkStatus status() const { return status_; }
  /// A sentence saying why there is no solution (or "solved").
  const char* reason() const;
  /// Analytic solutions before the joint-limit mapping (0..8).
  int num_candidates() const { return num_candidates_; }

  const UrIkSolution& operator[](int i) const { return solutions_[i]; }
  /// Bounds-checked access: std::logic_error when i is out of range.
  const UrIkSolution& at(int i) const;
  /// The solution nearest to the seed; std::logic_error carrying reason() when there is none.
  const UrIkSolution& best() const;
  const UrIkSolution* begin() const { return solutions_.data(); }
  const UrIkSolution* end() const { return solutions_.data() + size_; }

 private:
  friend class UrKinematics;

  std::array<UrIkSolution, kMaxSolutions> solutions_{};
  int size_ = 0;
  int num_candidates_ = 0;
  UrIkStatus status_ = UrIkStatus::kInvalidTarget;
};

}  // namespace tracepick::motion
