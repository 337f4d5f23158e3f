#include "tracepick/plants/parts/mass_properties.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace tracepick::parts {

MassProperties ComputeMassProperties(const TriangleMesh& mesh_M, double density, const std::string& what) {
  if (!(std::isfinite(density) && density > 0.0)) {
    throw std::invalid_argument(what + ": density must be finite and > 0, got " + std::to_string(density));
  }
  mesh_M.Validate(what);
  double six_volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // 24 x first moment
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // 120 x second moment, integral of x x^T
  Eigen::Vector3d area_sum = Eigen::Vector3d::Zero();  // 2 x sum of face area vectors
  double area_total = 0.0;
  for (const auto& t : mesh_M.triangles) {
    const Eigen::Vector3d& a = mesh_M.vertices[t[0]];
    const Eigen::Vector3d& b = mesh_M.vertices[t[1]];
    const Eigen::Vector3d& c = mesh_M.vertices[t[2]];
    const double det = a.dot(b.cross(c));  // 6 x signed volume of the tetrahedron (0, a, b, c)
    const Eigen::Vector3d s = a + b + c;
    const Eigen::Vector3d area = (b - a).cross(c - a);
    area_sum += area;
    area_total += area.norm();
    six_volume += det;
    first += det * s;
    // Integral of x x^T over the tetrahedron = det / 120 (a a^T + b b^T + c c^T + s s^T).
    second += det * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  // A closed surface's area vectors sum to zero; a hole leaves its own area vector (and would
  // make the divergence-theorem volume depend on the origin). Float STL rounding stays ~1e-7.
  if (area_sum.norm() > 1e-6 * area_total) {
    throw std::invalid_argument(what + ": mesh is open (a hole of about " + std::to_string(0.5 * area_sum.norm()) +
                                " m^2: its face area vectors do not sum to zero)");
  }
  MassProperties out;
  out.volume = six_volume / 6.0;
  if (!(out.volume > 0.0) || !std::isfinite(out.volume)) {
    throw std::invalid_argument(what + ": mesh volume is " + std::to_string(out.volume) +
                                " m^3 (must be > 0): the mesh is open or wound inward");
  }
  out.mass = density * out.volume;
  out.com_M = first / (4.0 * six_volume);
  const Eigen::Matrix3d covariance =
      density * second / 120.0 - out.mass * out.com_M * out.com_M.transpose();  // about the COM
  out.inertia_com_M = covariance.trace() * Eigen::Matrix3d::Identity() - covariance;
  out.inertia_com_M = 0.5 * (out.inertia_com_M + out.inertia_com_M.transpose()).eval();
  return out;
}

PrincipalAxes ComputePrincipalAxes(const MassProperties& props) {
  const Eigen::Matrix3d& I = props.inertia_com_M;
  PrincipalAxes out;
  out.X_MP.translation() = props.com_M;
  const double scale = I.diagonal().cwiseAbs().maxCoeff();
  const double off = std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))});
  if (off <= 1e-9 * scale) {
    out.moments = I.diagonal();
    return out;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I);
  const Eigen::Matrix3d V = solver.eigenvectors();
  // The eigenvector order and signs are arbitrary: pick the permutation closest to M's axes.
  std::array<int, 3> perm{0, 1, 2}, best = perm;
  double best_score = -1.0;
  do {
    const double score = std::abs(V(0, perm[0])) + std::abs(V(1, perm[1])) + std::abs(V(2, perm[2]));
    if (score > best_score) {
      best_score = score;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) {
    R.col(i) = V.col(best[i]);
    if (R(i, i) < 0.0) R.col(i) = -R.col(i);
    out.moments[i] = solver.eigenvalues()[best[i]];
  }
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  out.X_MP.linear() = R;
  return out;
}

}  // namespace tracepick::parts
