#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tracepick::perception {

/// The result of fitting X_RP (pose of the tracker frame P in the robot base R) to point pairs
/// p_R[i] ~ X_RP p_P[i] (the same physical point measured in both frames).
struct RigidFit {
  Eigen::Isometry3d X_RP{Eigen::Isometry3d::Identity()};
  std::vector<double> residuals_m;  ///< |X_RP p_P[i] - p_R[i]| for every pair given (m)
  double rms_m{0.0};                ///< root mean square of residuals_m
  std::string method;               ///< "three-point" or "lstsq"
};

/// Throws std::invalid_argument naming `who`, the pair index and what is wrong, unless there are
/// >= 3 pairs of equal count, all finite, with no repeated point (closer than `min_spacing_m`)
/// and not collinear: the smallest singular value of the centred points must exceed
/// `min_spread_m` (m, RMS distance off the best line) in both frames, or the rotation about that
/// line is undetermined.
void CheckPointPairs(const char* who, const std::vector<Eigen::Vector3d>& p_P,
                     const std::vector<Eigen::Vector3d>& p_R, double min_spacing_m = 1e-3,
                     double min_spread_m = 1e-3);

/// The thesis's three-point method (section 3.3.1, eq. 3.8-3.25) on the first three pairs; the
/// residuals cover all pairs, so extra rows become a held-out check. A workpiece frame U is put
/// on the points M1, M2, M3 (origin M1, x towards M2, M3 in the xy plane, eq. 3.8-3.10), once from
/// the robot's and once from the tracker's measurements; then R_RP = R_RU R_UP (eq. 3.21) and
/// the translation follows from a point (eq. 3.22-3.25). We build U's axes by Gram-Schmidt
/// instead of solving the roll-pitch-yaw equations 3.16-3.20: it is the same frame, but eq. 3.17
/// divides by sin(phi) (singular for M2 - M1 along the robot x axis) and 3.20 as printed does not
/// reduce to the Gram-Schmidt solution, so we do not transcribe it. The translation uses the
/// centroid of the three points (eq. 3.25 with the mean point), which averages their noise.
/// Throws std::invalid_argument (CheckPointPairs on the first three) for degenerate input.
RigidFit FitThreePoint(const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R);

/// Least squares over all N >= 3 pairs: min sum |R p_P + t - p_R|^2 over rotations (Umeyama /
/// Kabsch via Eigen::umeyama, no scaling). Throws std::invalid_argument for degenerate input.
RigidFit FitLeastSquares(const std::vector<Eigen::Vector3d>& p_P, const std::vector<Eigen::Vector3d>& p_R);

/// |X_RP p_P[i] - p_R[i]| for each pair: the error on points that were NOT used for the fit (a
/// small fit residual alone does not prove accuracy). Throws std::invalid_argument for different
/// counts or non-finite values.
std::vector<double> TransferErrors(const Eigen::Isometry3d& X_RP, const std::vector<Eigen::Vector3d>& p_P,
                                   const std::vector<Eigen::Vector3d>& p_R);

/// Leave-one-out check of the least-squares fit: entry i is the transfer error of pair i under
/// the fit of all other pairs. Needs N >= 4 and every (N-1)-subset non-degenerate.
std::vector<double> LeaveOneOutErrors(const std::vector<Eigen::Vector3d>& p_P,
                                      const std::vector<Eigen::Vector3d>& p_R);

/// Translation (m) and rotation (rad) distance between two poses: |t_a - t_b| and the angle of
/// R_a^T R_b.
double TranslationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace tracepick::perception
