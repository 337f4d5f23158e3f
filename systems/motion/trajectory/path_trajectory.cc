#include "tracepick/systems/motion/trajectory/path_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tracepick::motion {
namespace {

// Cubic Hermite basis on a piece of length h, at u = (s - s_k) / h in [0, 1].
struct Hermite {
  double h00, h10, h01, h11;     // position
  double d00, d10, d01, d11;     // d/ds
  double dd00, dd10, dd01, dd11; // d2/ds2
};

Hermite Basis(double u, double h) {
  const double u2 = u * u, u3 = u2 * u;
  Hermite b;
  b.h00 = 2 * u3 - 3 * u2 + 1;
  b.h10 = (u3 - 2 * u2 + u) * h;
  b.h01 = -2 * u3 + 3 * u2;
  b.h11 = (u3 - u2) * h;
  b.d00 = (6 * u2 - 6 * u) / h;
  b.d10 = 3 * u2 - 4 * u + 1;
  b.d01 = (-6 * u2 + 6 * u) / h;
  b.d11 = 3 * u2 - 2 * u;
  b.dd00 = (12 * u - 6) / (h * h);
  b.dd10 = (6 * u - 4) / h;
  b.dd01 = (-12 * u + 6) / (h * h);
  b.dd11 = (6 * u - 2) / h;
  return b;
}

// Largest |p(u)| of the quadratic through p(0), p(1/2), p(1) on [0, 1].
double MaxAbsQuadratic(double p0, double pm, double p1) {
  // p(u) = a u^2 + b u + c.
  const double c = p0;
  const double a = 2 * p1 - 4 * pm + 2 * p0;
  const double b = p1 - p0 - a;
  double best = std::max(std::abs(p0), std::abs(p1));
  if (a != 0.0) {
    const double u = -b / (2 * a);
    if (u > 0.0 && u < 1.0) best = std::max(best, std::abs((a * u + b) * u + c));
  }
  return best;
}

}  // namespace

// Consecutive waypoints closer than this (rad, joint-space chord; a few tenths of a mm at the tool)
// are one: such a sample adds no geometry, but the Hermite piece through it bends the curve
// within that length, and the path-speed bound sqrt(a / 2 |q''|) would crawl along the whole path
// (a start reference 1e-7 rad from the first IK sample made a 4 cm lift take 52 s).
constexpr double kMergeDistance = 1e-4;

PathTrajectory::PathTrajectory(const std::vector<Eigen::VectorXd>& waypoints, const KinematicLimits& limits) {
  limits.Validate();
  if (waypoints.empty()) throw std::logic_error("PathTrajectory: the waypoint list is empty");
  const int n = limits.num_joints();
  std::vector<Eigen::VectorXd> merged;
  for (size_t k = 0; k < waypoints.size(); ++k) {
    const Eigen::VectorXd& q = waypoints[k];
    if (q.size() != n) {
      throw std::logic_error("PathTrajectory: waypoint " + std::to_string(k) + " has " + std::to_string(q.size()) +
                             " joints but the limits have " + std::to_string(n));
    }
    if (!q.allFinite()) throw std::logic_error("PathTrajectory: waypoint " + std::to_string(k) + " is not finite");
    if (merged.empty() || (q - merged.back()).norm() > kMergeDistance) {
      merged.push_back(q);
    } else if (k + 1 == waypoints.size() && merged.size() > 1) {
      merged.back() = q;  // the end stays exact: the near one before it goes
    }
  }
  // A last waypoint near the first (and nothing between) is still a motion, if a tiny one.
  if (merged.size() == 1 && (waypoints.back() - merged.front()).norm() > 0.0) merged.push_back(waypoints.back());
  const int m = static_cast<int>(merged.size());
  points_.resize(n, m);
  for (int k = 0; k < m; ++k) points_.col(k) = merged[k];
  knots_.assign(m, 0.0);
  for (int k = 1; k < m; ++k) knots_[k] = knots_[k - 1] + (points_.col(k) - points_.col(k - 1)).norm();
  tangents_ = Eigen::MatrixXd::Zero(n, m);
  if (m == 1) return;  // at rest: zero-duration profile
  for (int k = 0; k < m; ++k) {
    const int a = std::max(0, k - 1), b = std::min(m - 1, k + 1);
    tangents_.col(k) = (points_.col(b) - points_.col(a)) / (knots_[b] - knots_[a]);
  }

  // Exact maxima of |q'| and |q''| per joint over every piece.
  Eigen::VectorXd d1 = Eigen::VectorXd::Zero(n), d2 = Eigen::VectorXd::Zero(n);
  for (int k = 0; k + 1 < m; ++k) {
    const double h = knots_[k + 1] - knots_[k];
    const Hermite b0 = Basis(0.0, h), bm = Basis(0.5, h), b1 = Basis(1.0, h);
    for (int i = 0; i < n; ++i) {
      const double p0 = points_(i, k), p1 = points_(i, k + 1), m0 = tangents_(i, k), m1 = tangents_(i, k + 1);
      auto first = [&](const Hermite& b) { return b.d00 * p0 + b.d10 * m0 + b.d01 * p1 + b.d11 * m1; };
      auto second = [&](const Hermite& b) { return b.dd00 * p0 + b.dd10 * m0 + b.dd01 * p1 + b.dd11 * m1; };
      d1[i] = std::max(d1[i], MaxAbsQuadratic(first(b0), first(bm), first(b1)));
      d2[i] = std::max({d2[i], std::abs(second(b0)), std::abs(second(b1))});
    }
  }
  double v = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    if (d1[i] > 0.0) v = std::min(v, limits.max_velocity[i] / d1[i]);
    if (d2[i] > 0.0) v = std::min(v, std::sqrt(limits.max_acceleration[i] / (2.0 * d2[i])));
  }
  double a = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    if (d1[i] > 0.0) a = std::min(a, (limits.max_acceleration[i] - d2[i] * v * v) / d1[i]);
  }
  max_path_velocity_ = v;
  max_path_acceleration_ = a;
  profile_ = TrapezoidalProfile::TimeOptimal(length(), v, a);
}

double PathTrajectory::duration() const {
  if (!braked()) return profile_.duration();
  return brake_time_ + (brake_v_ > 0.0 ? brake_v_ / brake_a_ : 0.0);
}

ProfileSample PathTrajectory::PathAt(double t) const {
  if (t < brake_time_) return profile_.Evaluate(t);
  const double tau = std::min(t, duration()) - brake_time_;
  ProfileSample s;
  const double a = brake_v_ > 0.0 ? brake_a_ : 0.0;
  s.position = brake_s_ + brake_v_ * tau - 0.5 * a * tau * tau;
  s.velocity = std::max(0.0, brake_v_ - a * tau);
  s.acceleration = s.velocity > 0.0 ? -a : 0.0;
  return s;
}

PathTrajectory PathTrajectory::BrakedAt(double t, double deceleration) const {
  if (std::isnan(t)) throw std::logic_error("PathTrajectory::BrakedAt: t is NaN");
  if (!(deceleration >= 0.0) || !std::isfinite(deceleration)) {
    throw std::logic_error("PathTrajectory::BrakedAt: deceleration must be >= 0 and finite, got " +
                           std::to_string(deceleration));
  }
  PathTrajectory braked = *this;
  if (points_.cols() == 1 || t <= 0.0 || t >= duration()) return braked;
  const ProfileSample s = PathAt(t);
  braked.brake_time_ = t;
  braked.brake_s_ = s.position;
  braked.brake_v_ = std::max(0.0, s.velocity);
  braked.brake_a_ = deceleration > 0.0 ? deceleration : max_path_acceleration_;
  return braked;
}

JointTrajectory::State PathTrajectory::Evaluate(double t) const {
  if (std::isnan(t)) throw std::logic_error("PathTrajectory::Evaluate: t is NaN");
  const int n = num_joints();
  const int m = static_cast<int>(points_.cols());
  JointTrajectory::State state;
  state.velocity = Eigen::VectorXd::Zero(n);
  state.acceleration = Eigen::VectorXd::Zero(n);
  state.jerk = Eigen::VectorXd::Zero(n);
  if (m == 1 || t <= 0.0) {
    state.position = points_.col(0);
    return state;
  }
  if (t >= duration() && !braked()) {
    state.position = points_.col(m - 1);  // bit-exact end, at rest
    return state;
  }
  const ProfileSample s = PathAt(t);
  const double sp = std::clamp(s.position, 0.0, length());
  const int k = std::clamp(static_cast<int>(std::upper_bound(knots_.begin(), knots_.end(), sp) - knots_.begin()) - 1,
                           0, m - 2);
  const double h = knots_[k + 1] - knots_[k];
  const Hermite b = Basis((sp - knots_[k]) / h, h);
  const auto p0 = points_.col(k), p1 = points_.col(k + 1), m0 = tangents_.col(k), m1 = tangents_.col(k + 1);
  state.position = b.h00 * p0 + b.h10 * m0 + b.h01 * p1 + b.h11 * m1;
  const Eigen::VectorXd dq = b.d00 * p0 + b.d10 * m0 + b.d01 * p1 + b.d11 * m1;
  const Eigen::VectorXd ddq = b.dd00 * p0 + b.dd10 * m0 + b.dd01 * p1 + b.dd11 * m1;
  state.velocity = dq * s.velocity;
  state.acceleration = dq * s.acceleration + ddq * (s.velocity * s.velocity);
  return state;
}

JointTrajectory::Samples PathTrajectory::Sample(double dt) const {
  if (!(dt > 0.0) || !std::isfinite(dt) || duration() / dt > 1e8) {
    throw std::logic_error("PathTrajectory::Sample: dt = " + std::to_string(dt) +
                           " must be positive, finite and give at most 1e8 samples");
  }
  const int count = static_cast<int>(std::floor(duration() / dt)) + 1;
  const bool extra = (count - 1) * dt < duration();
  const int total = count + (extra ? 1 : 0);
  JointTrajectory::Samples out;
  out.times.resize(total);
  out.position.resize(num_joints(), total);
  out.velocity.resize(num_joints(), total);
  out.acceleration.resize(num_joints(), total);
  out.jerk = Eigen::MatrixXd::Zero(num_joints(), total);
  for (int i = 0; i < total; ++i) {
    const double t = (extra && i == total - 1) ? duration() : i * dt;
    const JointTrajectory::State s = Evaluate(t);
    out.times[i] = t;
    out.position.col(i) = s.position;
    out.velocity.col(i) = s.velocity;
    out.acceleration.col(i) = s.acceleration;
  }
  return out;
}

}  // namespace tracepick::motion
