#include "tracepick/systems/motion/ik/numeric_ik_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <nlopt.hpp>

namespace tracepick::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();
using Clock = std::chrono::steady_clock;

// Levenberg-Marquardt damping (in the units of J J^T, m^2 for an arm of about a metre): start
// value and range. Damping that grows past kMaxLambda means no step decreases the error: the
// iteration has stalled in a local minimum or against the limits.
constexpr double kInitialLambda = 1e-3;
constexpr double kMinLambda = 1e-12;
constexpr double kMaxLambda = 1e6;
// Damping after an accepted / a rejected step (tuned on random UR10 poses: fewer iterations
// than the classic 0.1 / 10).
constexpr double kLambdaDown = 0.3;
constexpr double kLambdaUp = 4.0;
// A step this small (rad or m) that still decreases the error is a stationary point.
constexpr double kMinStep = 1e-14;
// Stall test: the error must halve every kProgressWindow iterations. Converging iterations do
// (quadratically near the end); creeping ones rarely get there, and a restart is cheaper.
constexpr int kProgressWindow = 10;
constexpr double kProgressFactor = 0.5;

std::string Fmt(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Uniform in [0, 1) from the top 53 bits: unlike std::uniform_real_distribution, the same on
// every standard library, so restarts (and results) do not depend on the toolchain.
double Uniform01(std::mt19937_64* rng) { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; }

// The representation q + 2 pi k within [lo, hi] nearest to `target` (q itself when none
// exists). q must be finite.
double WrapNear(double q, double target, double lo, double hi) {
  const double k_lo = std::isfinite(lo) ? std::ceil((lo - q) / kTwoPi) : -kInf;
  const double k_hi = std::isfinite(hi) ? std::floor((hi - q) / kTwoPi) : kInf;
  if (k_lo > k_hi) return q;
  const double k = std::clamp(std::round((target - q) / kTwoPi), k_lo, k_hi);
  return q + kTwoPi * k;
}

// The target, and how the mode measures and linearises the error of a pose X = X_RF(q).
class Task {
 public:
  Task(const Eigen::Isometry3d& X_target, const NumericIkOptions& options)
      : mode_(options.mode),
        p_target_(X_target.translation()),
        R_target_(X_target.linear()),
        w_p_(options.position_weight),
        w_r_(options.rotation_weight),
        tol_p_(options.position_tolerance),
        tol_r_(options.rotation_tolerance) {}

  int rows() const {
    switch (mode_) {
      case IkMode::kFullPose: return 6;
      case IkMode::kPositionOnly: return 3;
      case IkMode::kFreeYaw: return 5;
    }
    return 6;
  }

  // Position error (m) and rotation error (rad) as the mode defines them.
  void Measure(const Eigen::Isometry3d& X, double* position_error, double* rotation_error) const {
    *position_error = (p_target_ - X.translation()).norm();
    switch (mode_) {
      case IkMode::kFullPose:
        *rotation_error = RotationVector(X.linear()).norm();
        break;
      case IkMode::kPositionOnly:
        *rotation_error = 0.0;
        break;
      case IkMode::kFreeYaw: {
        const Eigen::Vector3d z = X.linear().col(2), z_target = R_target_.col(2);
        *rotation_error = std::atan2(z.cross(z_target).norm(), z.dot(z_target));
        break;
      }
    }
  }

  bool Converged(double position_error, double rotation_error) const {
    return position_error <= tol_p_ && rotation_error <= tol_r_;
  }

  // Weighted residual e (rows()) and task Jacobian Jt (rows() x n) with Jt dq ~ e reducing the
  // error, from X and the chain's 6 x n Jacobian J (angular rows on top). Returns 0.5 |e|^2.
  double Residual(const Eigen::Isometry3d& X, const Eigen::MatrixXd& J, Eigen::VectorXd* e, Eigen::MatrixXd* Jt) const {
    const Eigen::Vector3d e_p = p_target_ - X.translation();
    switch (mode_) {
      case IkMode::kFullPose:
        e->head<3>() = w_r_ * RotationVector(X.linear());
        e->tail<3>() = w_p_ * e_p;
        *Jt = J;
        Jt->topRows<3>() *= w_r_;
        Jt->bottomRows<3>() *= w_p_;
        break;
      case IkMode::kPositionOnly:
        *e = w_p_ * e_p;
        *Jt = w_p_ * J.bottomRows(3);
        break;
      case IkMode::kFreeYaw: {
        // Only the rotation that tilts z matters: project the angular error and Jacobian on two
        // directions u, v normal to the current z, so rotation about z is left unlimited.
        const Eigen::Vector3d z = X.linear().col(2), z_target = R_target_.col(2);
        const Eigen::Vector3d c = z.cross(z_target);
        const double s = c.norm(), angle = std::atan2(s, z.dot(z_target));
        const Eigen::Vector3d u = (std::abs(z.x()) < 0.9 ? z.cross(Eigen::Vector3d::UnitX())
                                                         : z.cross(Eigen::Vector3d::UnitY())).normalized();
        const Eigen::Vector3d v = z.cross(u);
        // Antiparallel axes: any tilt axis normal to z will do.
        const Eigen::Vector3d w = s > 1e-12 ? Eigen::Vector3d(c * (angle / s)) : Eigen::Vector3d(u * angle);
        (*e)[0] = w_r_ * u.dot(w);
        (*e)[1] = w_r_ * v.dot(w);
        e->tail<3>() = w_p_ * e_p;
        Jt->row(0).noalias() = w_r_ * u.transpose() * J.topRows<3>();
        Jt->row(1).noalias() = w_r_ * v.transpose() * J.topRows<3>();
        Jt->bottomRows<3>() = w_p_ * J.bottomRows<3>();
        break;
      }
    }
    return 0.5 * e->squaredNorm();
  }

  // The SLSQP objective: a smooth squared error whose gradient is exact (the rotation vector's
  // is only exact at zero error), 0.5 (w_p^2 |p - p*|^2 + w_r^2 theta^2) to second order.
  // dr/dq_i = omega_i x r for every axis r of F, with omega_i the i-th angular column of J.
  double Objective(const Eigen::Isometry3d& X, const Eigen::MatrixXd& J, double* gradient) const {
    const Eigen::Vector3d d_p = X.translation() - p_target_;
    double f = 0.5 * w_p_ * w_p_ * d_p.squaredNorm();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();  // d f_rot / d omega = -c
    const Eigen::Matrix3d& R = X.linear();
    switch (mode_) {
      case IkMode::kFullPose:
        // sum_k |r_k - r*_k|^2 = 4 (1 - cos theta).
        f += 0.25 * w_r_ * w_r_ * (R - R_target_).squaredNorm();
        for (int k = 0; k < 3; ++k) c += R.col(k).cross(R_target_.col(k));
        c *= 0.5 * w_r_ * w_r_;
        break;
      case IkMode::kPositionOnly:
        break;
      case IkMode::kFreeYaw:
        // |z - z*|^2 = 2 (1 - cos theta).
        f += 0.5 * w_r_ * w_r_ * (R.col(2) - R_target_.col(2)).squaredNorm();
        c = w_r_ * w_r_ * R.col(2).cross(R_target_.col(2));
        break;
    }
    if (gradient != nullptr) {
      const Eigen::Vector3d g_p = w_p_ * w_p_ * d_p;
      for (Eigen::Index i = 0; i < J.cols(); ++i) {
        gradient[i] = g_p.dot(J.col(i).tail<3>()) - c.dot(J.col(i).head<3>());
      }
    }
    return f;
  }

 private:
  // log(R* R^T) as a rotation vector in R (the root frame), via the quaternion for accuracy
  // at small and large angles.
  Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) const {
    Eigen::Quaterniond q(Eigen::Matrix3d(R_target_ * R.transpose()));
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const double s = q.vec().norm();
    if (s < 1e-12) return 2.0 * q.vec() / q.w();
    return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
  }

  IkMode mode_;
  Eigen::Vector3d p_target_;
  Eigen::Matrix3d R_target_;
  double w_p_, w_r_, tol_p_, tol_r_;
};

// One search (starts, local iterations, bookkeeping) for one Solve call within bounds
// [lo, hi]. Buffers are sized once, so the iterations do not allocate.
class Search {
 public:
  Search(const KinematicChain& chain, const Task& task, Eigen::VectorXd lo, Eigen::VectorXd hi,
         const NumericIkOptions& options, IkStrategy strategy, bool has_deadline, Clock::time_point deadline)
      : chain_(chain),
        task_(task),
        options_(options),
        strategy_(strategy),
        n_(chain.num_joints()),
        m_(task.rows()),
        lo_(std::move(lo)),
        hi_(std::move(hi)),
        has_deadline_(has_deadline),
        deadline_(deadline) {
    for (int i = 0; i < n_; ++i) revolute_.push_back(chain.joint_types()[i] != JointType::kPrismatic);
    J_.resize(6, n_);
    J_try_.resize(6, n_);
    Jt_.resize(m_, n_);
    Jt_try_.resize(m_, n_);
    Jw_.resize(m_, n_);
    e_.resize(m_);
    e_try_.resize(m_);
    e_work_.resize(m_);
    q_try_.resize(n_);
    dq_.resize(n_);
    locked_.assign(n_, false);
    if (m_ <= n_) {
      B_.resize(m_, m_);
      y_.resize(m_);
    } else {
      A_.resize(n_, n_);
      g_.resize(n_);
    }
    lm_end_.resize(n_);
    sqp_q_.resize(n_);
    sqp_best_q_.resize(n_);
  }

  int iterations() const { return iterations_; }
  int sqp_evaluations() const { return sqp_evaluations_; }
  bool timed_out() const { return timed_out_; }

  // The local iterations from `start` (in bounds). `q` gets the end point (in bounds); true
  // when it is within tolerance.
  bool Attempt(const Eigen::VectorXd& start, Eigen::VectorXd* q) {
    *q = start;
    if (strategy_ != IkStrategy::kSqpOnly && Lm(q, options_.max_iterations)) return true;
    if (strategy_ == IkStrategy::kNewtonOnly || timed_out_) return false;
    // SLSQP from the same start (as TRAC-IK races both from one seed): where damped least
    // squares ran into a limit, the bounded SQP often takes another way round. A stall away
    // from the limits is a plain local minimum, for which a restart is cheaper.
    if (strategy_ == IkStrategy::kCombined && !AtBound(*q)) return false;
    double lm_cost = kInf;
    if (strategy_ == IkStrategy::kCombined) {
      lm_end_ = *q;
      lm_cost = Cost(*q);
    }
    *q = start;
    if (Sqp(q)) return true;
    if (strategy_ == IkStrategy::kSqpOnly || timed_out_) return false;
    // SLSQP converges linearly near the end: let Newton finish from its best point.
    if (Lm(q, options_.max_iterations)) return true;
    if (lm_cost < Cost(*q)) *q = lm_end_;
    return false;
  }

  // 0.5 |e|^2 and the errors at q.
  double Cost(const Eigen::VectorXd& q, double* position_error = nullptr, double* rotation_error = nullptr) {
    chain_.CalcPoseAndJacobian(q, &X_try_, J_try_);
    double p = 0.0, r = 0.0;
    task_.Measure(X_try_, &p, &r);
    if (position_error != nullptr) *position_error = p;
    if (rotation_error != nullptr) *rotation_error = r;
    return task_.Residual(X_try_, J_try_, &e_try_, &Jt_try_);
  }

  // A random start: uniform within finite bounds; within pi (or 1 m) of `center` otherwise.
  void RandomStart(const Eigen::VectorXd& center, std::mt19937_64* rng, Eigen::VectorXd* q) const {
    for (int i = 0; i < n_; ++i) {
      const double u = Uniform01(rng);
      if (std::isfinite(lo_[i]) && std::isfinite(hi_[i])) {
        (*q)[i] = lo_[i] + u * (hi_[i] - lo_[i]);
      } else {
        const double half_width = revolute_[i] ? kPi : 1.0;
        (*q)[i] = std::clamp(center[i] + (2.0 * u - 1.0) * half_width, lo_[i], hi_[i]);
      }
    }
  }

  bool AtBound(const Eigen::VectorXd& q) const {
    for (int i = 0; i < n_; ++i) {
      if (q[i] <= lo_[i] || q[i] >= hi_[i]) return true;
    }
    return false;
  }

  bool TimeUp() {
    if (has_deadline_ && !timed_out_ && Clock::now() >= deadline_) timed_out_ = true;
    return timed_out_;
  }

 private:
  // Levenberg-Marquardt from q (in bounds), in place; true when converged.
  bool Lm(Eigen::VectorXd* q, int max_iterations) {
    chain_.CalcPoseAndJacobian(*q, &X_, J_);
    double cost = task_.Residual(X_, J_, &e_, &Jt_);
    double position_error = 0.0, rotation_error = 0.0;
    task_.Measure(X_, &position_error, &rotation_error);
    if (task_.Converged(position_error, rotation_error)) return true;
    double lambda = kInitialLambda;
    double cost_checkpoint = cost;
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      if (TimeUp()) return false;
      if (iteration > 0 && iteration % kProgressWindow == 0) {
        if (cost > kProgressFactor * cost_checkpoint) return false;
        cost_checkpoint = cost;
      }
      ++iterations_;
      Step(*q, lambda);
      chain_.CalcPoseAndJacobian(q_try_, &X_try_, J_try_);
      const double cost_try = task_.Residual(X_try_, J_try_, &e_try_, &Jt_try_);
      if (cost_try < cost) {
        q->swap(q_try_);
        std::swap(X_, X_try_);
        J_.swap(J_try_);
        Jt_.swap(Jt_try_);
        e_.swap(e_try_);
        cost = cost_try;
        lambda = std::max(lambda * kLambdaDown, kMinLambda);
        task_.Measure(X_, &position_error, &rotation_error);
        if (task_.Converged(position_error, rotation_error)) return true;
        if (dq_.lpNorm<Eigen::Infinity>() < kMinStep) return false;
      } else {
        lambda *= kLambdaUp;
        if (lambda > kMaxLambda) return false;
      }
    }
    return false;
  }

  // The damped step from q into q_try_. A joint the step would take out of bounds moves by
  // 2 pi where that lands inside (revolute); else it is pinned at the bound and the step is
  // solved again for the others, so the limits do not simply eat the step.
  void Step(const Eigen::VectorXd& q, double lambda) {
    Jw_ = Jt_;
    e_work_ = e_;
    std::fill(locked_.begin(), locked_.end(), false);
    for (int pass = 0; pass <= n_; ++pass) {
      SolveDamped(lambda);
      bool pinned = false;
      for (int i = 0; i < n_; ++i) {
        if (locked_[i]) continue;
        double value = q[i] + dq_[i];
        if (value > hi_[i] || value < lo_[i]) {
          if (revolute_[i]) {
            const double wrapped = value > hi_[i] ? value - kTwoPi * std::ceil((value - hi_[i]) / kTwoPi)
                                                  : value + kTwoPi * std::ceil((lo_[i] - value) / kTwoPi);
            if (wrapped >= lo_[i] && wrapped <= hi_[i]) {
              q_try_[i] = wrapped;
              continue;
            }
          }
          const double bound = value > hi_[i] ? hi_[i] : lo_[i];
          e_work_.noalias() -= Jw_.col(i) * (bound - q[i]);
          Jw_.col(i).setZero();
          locked_[i] = true;
          pinned = true;
          value = bound;
        }
        q_try_[i] = value;
      }
      if (!pinned) break;
    }
    // Pinned joints keep their move in dq_ for the stationarity test.
    for (int i = 0; i < n_; ++i) {
      if (locked_[i]) dq_[i] = q_try_[i] - q[i];
    }
  }

  // dq_ = Jw^T (Jw Jw^T + lambda I)^-1 e_work = (Jw^T Jw + lambda I)^-1 Jw^T e_work, whichever
  // system is smaller.
  void SolveDamped(double lambda) {
    if (m_ <= n_) {
      B_.noalias() = Jw_ * Jw_.transpose();
      B_.diagonal().array() += lambda;
      llt_m_.compute(B_);
      y_ = llt_m_.solve(e_work_);
      dq_.noalias() = Jw_.transpose() * y_;
    } else {
      A_.noalias() = Jw_.transpose() * Jw_;
      A_.diagonal().array() += lambda;
      llt_n_.compute(A_);
      g_.noalias() = Jw_.transpose() * e_work_;
      dq_ = llt_n_.solve(g_);
    }
  }

  // NLopt SLSQP from q, in place (q gets the best point seen); true when converged.
  bool Sqp(Eigen::VectorXd* q) {
    if (opt_ == nullptr) {
      opt_ = std::make_unique<nlopt::opt>(nlopt::LD_SLSQP, static_cast<unsigned>(n_));
      opt_->set_lower_bounds(std::vector<double>(lo_.data(), lo_.data() + n_));
      opt_->set_upper_bounds(std::vector<double>(hi_.data(), hi_.data() + n_));
      opt_->set_min_objective(&Search::SqpObjective, this);
      // Only the callback's tolerance test and the evaluation budget stop it.
      opt_->set_maxeval(options_.max_sqp_evaluations);
      opt_->set_ftol_rel(0.0);
      opt_->set_xtol_rel(0.0);
      x_.resize(n_);
    }
    if (has_deadline_) {
      const double left = std::chrono::duration<double>(deadline_ - Clock::now()).count();
      if (left <= 0.0) {
        timed_out_ = true;
        return false;
      }
      opt_->set_maxtime(left);
    }
    for (int i = 0; i < n_; ++i) x_[i] = (*q)[i];
    sqp_best_cost_ = kInf;
    sqp_converged_ = false;
    double f = 0.0;
    try {
      opt_->optimize(x_, f);
    } catch (const std::exception&) {
      // Forced stop (converged or out of time), roundoff or a failed line search: the best
      // point seen is kept either way.
    }
    if (std::isfinite(sqp_best_cost_)) *q = sqp_best_q_;
    return sqp_converged_;
  }

  static double SqpObjective(unsigned n, const double* x, double* gradient, void* data) {
    auto* self = static_cast<Search*>(data);
    for (unsigned i = 0; i < n; ++i) {
      // SLSQP keeps to the bounds; clamping guards against its rounding and any NaN step.
      const double v = std::isnan(x[i]) ? self->lo_[i] : x[i];
      self->sqp_q_[i] = std::clamp(v, self->lo_[i], self->hi_[i]);
    }
    ++self->sqp_evaluations_;
    self->chain_.CalcPoseAndJacobian(self->sqp_q_, &self->X_, self->J_);
    const double f = self->task_.Objective(self->X_, self->J_, gradient);
    if (f < self->sqp_best_cost_) {
      self->sqp_best_cost_ = f;
      self->sqp_best_q_ = self->sqp_q_;
    }
    double position_error = 0.0, rotation_error = 0.0;
    self->task_.Measure(self->X_, &position_error, &rotation_error);
    if (self->task_.Converged(position_error, rotation_error)) {
      self->sqp_converged_ = true;
      self->sqp_best_q_ = self->sqp_q_;
      self->sqp_best_cost_ = -1.0;  // nothing replaces a converged point
      self->opt_->force_stop();
    } else if (self->TimeUp()) {
      self->opt_->force_stop();
    }
    return f;
  }

  const KinematicChain& chain_;
  const Task& task_;
  const NumericIkOptions& options_;
  const IkStrategy strategy_;
  const int n_, m_;
  const Eigen::VectorXd lo_, hi_;
  std::vector<bool> revolute_;
  const bool has_deadline_;
  const Clock::time_point deadline_;
  bool timed_out_ = false;
  int iterations_ = 0;
  int sqp_evaluations_ = 0;

  Eigen::Isometry3d X_ = Eigen::Isometry3d::Identity(), X_try_ = Eigen::Isometry3d::Identity();
  Eigen::MatrixXd J_, J_try_, Jt_, Jt_try_, Jw_;
  Eigen::VectorXd e_, e_try_, e_work_, q_try_, dq_, lm_end_;
  std::vector<bool> locked_;
  Eigen::MatrixXd B_, A_;
  Eigen::VectorXd y_, g_;
  Eigen::LLT<Eigen::MatrixXd> llt_m_, llt_n_;

  std::unique_ptr<nlopt::opt> opt_;
  std::vector<double> x_;
  Eigen::VectorXd sqp_q_, sqp_best_q_;
  double sqp_best_cost_ = kInf;
  bool sqp_converged_ = false;
};

// Weighted squared distance sum_i w_i (a_i - b_i)^2.
double SeedDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& weights) {
  return (weights.array() * (a - b).array().square()).sum();
}

}  // namespace

NumericIkSolver::NumericIkSolver(const KinematicChain& chain, NumericIkOptions options)
    : NumericIkSolver(chain, JointLimits::FromChain(chain), std::move(options)) {}

NumericIkSolver::NumericIkSolver(const KinematicChain& chain, const JointLimits& limits, NumericIkOptions options)
    : chain_(chain), limits_(limits), options_(std::move(options)) {
  const std::string where = "NumericIkSolver (" + chain_.root() + " -> " + chain_.tip() + ")";
  if (chain_.num_joints() == 0) throw std::logic_error(where + ": the chain has no movable joints");
  if (limits_.size() != chain_.num_joints()) {
    throw std::logic_error(where + ": joint limits '" + limits_.name() + "' have " + std::to_string(limits_.size()) +
                           " joints, the chain has " + std::to_string(chain_.num_joints()));
  }
  for (int i = 0; i < chain_.num_joints(); ++i) {
    if (limits_.joint_names()[i] != chain_.joint_names()[i]) {
      throw std::logic_error(where + ": joint limits '" + limits_.name() + "' name joint " + std::to_string(i) + " '" +
                             limits_.joint_names()[i] + "', the chain has '" + chain_.joint_names()[i] + "'");
    }
  }
  CheckOptions(options_);
}

void NumericIkSolver::CheckOptions(const NumericIkOptions& o) const {
  const std::string where = "NumericIkSolver: ";
  auto positive = [&](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0.0)) {
      throw std::logic_error(where + name + " must be finite and > 0, got " + Fmt(value));
    }
  };
  auto at_least = [&](int value, int least, const char* name) {
    if (value < least) {
      throw std::logic_error(where + name + " must be >= " + std::to_string(least) + ", got " + std::to_string(value));
    }
  };
  positive(o.position_tolerance, "position_tolerance");
  positive(o.rotation_tolerance, "rotation_tolerance");
  positive(o.position_weight, "position_weight");
  positive(o.rotation_weight, "rotation_weight");
  at_least(o.max_iterations, 1, "max_iterations");
  at_least(o.max_sqp_evaluations, 1, "max_sqp_evaluations");
  at_least(o.max_restarts, 0, "max_restarts");
  at_least(o.num_solutions, 1, "num_solutions");
  at_least(o.max_diagnosis_restarts, 0, "max_diagnosis_restarts");
  if (!(std::isfinite(o.max_time) && o.max_time >= 0.0)) {
    throw std::logic_error(where + "max_time must be finite and >= 0 (0: no limit), got " + Fmt(o.max_time));
  }
  if (o.joint_weights.size() != 0) {
    if (o.joint_weights.size() != num_joints()) {
      throw std::logic_error(where + "joint_weights has " + std::to_string(o.joint_weights.size()) +
                             " entries, the chain has " + std::to_string(num_joints()) + " joints");
    }
    for (Eigen::Index i = 0; i < o.joint_weights.size(); ++i) {
      if (!(std::isfinite(o.joint_weights[i]) && o.joint_weights[i] >= 0.0)) {
        throw std::logic_error(where + "joint_weights[" + std::to_string(i) + "] must be finite and >= 0, got " +
                               Fmt(o.joint_weights[i]));
      }
    }
  }
}

NumericIkResult NumericIkSolver::Solve(const Eigen::Isometry3d& X_RF,
                                       const Eigen::Ref<const Eigen::VectorXd>& seed) const {
  return Solve(X_RF, seed, options_);
}

NumericIkResult NumericIkSolver::Solve(const Eigen::Isometry3d& X_RF, const Eigen::Ref<const Eigen::VectorXd>& seed,
                                       const NumericIkOptions& options) const {
  if (&options != &options_) CheckOptions(options);
  const int n = num_joints();
  if (seed.size() != n) {
    throw std::logic_error("NumericIkSolver (" + chain_.root() + " -> " + chain_.tip() + "): the seed has " +
                           std::to_string(seed.size()) + " entries, the chain has " + std::to_string(n) + " joints");
  }
  const Clock::time_point start_time = Clock::now();
  const Eigen::VectorXd& lo = limits_.lower();
  const Eigen::VectorXd& hi = limits_.upper();
  const Eigen::VectorXd weights = options.joint_weights.size() == n ? options.joint_weights : Eigen::VectorXd::Ones(n);

  // The seed moved into the limits (2 pi first, then clamping); the middle of the limits for
  // a non-finite entry, so that even an error result holds finite, in-limit joints.
  NumericIkResult result;
  Eigen::VectorXd start(n);
  int bad_seed = -1;
  for (int i = 0; i < n; ++i) {
    double value = seed[i];
    if (!std::isfinite(value)) {
      if (bad_seed < 0) bad_seed = i;
      value = std::isfinite(lo[i]) && std::isfinite(hi[i]) ? 0.5 * (lo[i] + hi[i]) : 0.0;
    }
    if (chain_.joint_types()[i] != JointType::kPrismatic && (value < lo[i] || value > hi[i])) {
      value = WrapNear(value, value, lo[i], hi[i]);  // the smallest shift that lands inside
    }
    start[i] = std::clamp(value, lo[i], hi[i]);
  }
  result.q = start;
  auto finish = [&](IkStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    return result;
  };
  auto measure = [&](const Eigen::VectorXd& q, const Task& task) {
    task.Measure(chain_.CalcPose(q), &result.position_error, &result.rotation_error);
  };

  if (bad_seed >= 0) {
    return finish(IkStatus::kInvalidSeed, "seed[" + std::to_string(bad_seed) + "] (" + chain_.joint_names()[bad_seed] +
                                              ") is not finite: " + Fmt(seed[bad_seed]));
  }
  if (!X_RF.matrix().topRows<3>().allFinite()) {
    return finish(IkStatus::kInvalidTarget, "the target pose has non-finite entries");
  }
  if (options.mode != IkMode::kPositionOnly) {
    const Eigen::Matrix3d& R = X_RF.linear();
    const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
    if (!(orthonormality < 1e-6 && R.determinant() > 0.0)) {
      return finish(IkStatus::kInvalidTarget, "the target rotation is not orthonormal (|R^T R - I| = " +
                                                  Fmt(orthonormality) + ", det R = " + Fmt(R.determinant()) + ")");
    }
  }
  if (const auto violation = limits_.FindViolation(seed)) {
    if (options.seed_policy == IkSeedPolicy::kReject) {
      return finish(IkStatus::kSeedOutsideLimits, "the seed is outside joint limits '" + limits_.name() +
                                                      "': " + violation->ToString());
    }
    result.seed_adjusted = true;
  }

  const Task task(X_RF, options);
  const bool has_deadline = options.max_time > 0.0;
  const Clock::time_point deadline =
      start_time + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.max_time));
  Search search(chain_, task, lo, hi, options, options.strategy, has_deadline, deadline);
  std::mt19937_64 rng(options.random_seed);

  // Starts: the (adjusted) seed, then random ones. Solutions are moved by 2 pi towards the
  // seed; the nearest of those found wins. Without one, the smallest error is kept.
  Eigen::VectorXd q(n), trial(n), best_effort = start;
  double best_effort_cost = search.Cost(start);
  double best_distance = kInf;
  int restarts = 0;
  for (int k = 0; k <= options.max_restarts; ++k) {
    if (k > 0) {
      if (search.TimeUp()) break;
      search.RandomStart(start, &rng, &trial);
      ++restarts;
    } else {
      trial = start;
    }
    if (search.Attempt(trial, &q)) {
      for (int i = 0; i < n; ++i) {
        if (chain_.joint_types()[i] != JointType::kPrismatic) q[i] = WrapNear(q[i], start[i], lo[i], hi[i]);
      }
      ++result.solutions_found;
      const double distance = SeedDistance(q, start, weights);
      if (distance < best_distance) {
        best_distance = distance;
        result.q = q;
      }
      if (result.solutions_found >= options.num_solutions) break;
    } else {
      const double cost = search.Cost(q);
      if (cost < best_effort_cost) {
        best_effort_cost = cost;
        best_effort = q;
      }
    }
    if (search.timed_out()) break;
  }
  result.iterations = search.iterations();
  result.sqp_evaluations = search.sqp_evaluations();
  result.restarts = restarts;
  if (result.solutions_found > 0) {
    measure(result.q, task);
    return finish(IkStatus::kSolved, "solved");
  }
  result.q = best_effort;
  measure(result.q, task);
  const std::string best = "; the best has position error " + Fmt(result.position_error) + " m and rotation error " +
                           Fmt(result.rotation_error) + " rad";
  if (search.timed_out()) {
    return finish(IkStatus::kTimeout, "no solution within the time budget of " + Fmt(options.max_time) + " s (" +
                                          std::to_string(restarts) + " restarts)" + best);
  }
  const std::string spent = "no solution within tolerance from the seed and " + std::to_string(restarts) +
                            " random restarts (" + std::to_string(result.iterations) + " Newton iterations, " +
                            std::to_string(result.sqp_evaluations) + " SLSQP evaluations)";
  if (!options.diagnose_failures) return finish(IkStatus::kMaxIterations, spent + best);

  // Diagnosis: the same target without joint limits, Newton only (fast, and limits are what
  // SLSQP adds). A solution there says the limits are the problem.
  Search unlimited(chain_, task, Eigen::VectorXd::Constant(n, -kInf), Eigen::VectorXd::Constant(n, kInf), options,
                   IkStrategy::kNewtonOnly, has_deadline, deadline);
  std::mt19937_64 unlimited_rng(options.random_seed + 1);
  double unlimited_position_error = kInf, unlimited_rotation_error = kInf, unlimited_best_cost = kInf;
  for (int k = 0; k <= options.max_diagnosis_restarts && !unlimited.timed_out(); ++k) {
    if (k == 0) {
      trial = start;
    } else {
      unlimited.RandomStart(start, &unlimited_rng, &trial);
    }
    const bool solved = unlimited.Attempt(trial, &q);
    result.iterations = search.iterations() + unlimited.iterations();
    double position_error = 0.0, rotation_error = 0.0;
    const double cost = unlimited.Cost(q, &position_error, &rotation_error);
    if (cost < unlimited_best_cost) {
      unlimited_best_cost = cost;
      unlimited_position_error = position_error;
      unlimited_rotation_error = rotation_error;
    }
    if (!solved) continue;
    // Within the limits after all, once the revolute joints move by 2 pi?
    for (int i = 0; i < n; ++i) {
      if (chain_.joint_types()[i] != JointType::kPrismatic) q[i] = WrapNear(q[i], start[i], lo[i], hi[i]);
    }
    const auto violation = limits_.FindViolation(q);
    if (!violation) {
      result.q = q;
      result.solutions_found = 1;
      measure(result.q, task);
      return finish(IkStatus::kSolved, "solved");
    }
    return finish(IkStatus::kOutsideJointLimits, spent + ", but one without joint limits '" + limits_.name() +
                                                     "' (" + violation->ToString() + ")" + best);
  }
  if (unlimited.timed_out()) return finish(IkStatus::kTimeout, spent + ", and the time budget ran out" + best);
  return finish(IkStatus::kUnreachable, spent + ", not even without joint limits (closest: position error " +
                                            Fmt(unlimited_position_error) + " m, rotation error " +
                                            Fmt(unlimited_rotation_error) + " rad): the pose is out of reach" + best);
}

}  // namespace tracepick::motion
