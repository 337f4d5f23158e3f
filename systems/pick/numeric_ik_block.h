#pragma once

#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/motion/ik/numeric_ik_result.h"
#include "tracepick/systems/motion/ik/numeric_ik_solver.h"

namespace tracepick::pick {

/// Inverse kinematics of any serial chain of a URDF (motion::NumericIkSolver: Levenberg-Marquardt
/// + NLopt SLSQP with random restarts, within joint limits; full pose, position-only or free yaw),
/// as a block. Use it for robots without an analytic solver; for UR arms IkBlock is ~10x faster.
///
///   X_RF (Eigen::Isometry3d) ──▶ ┌────────────────┐ ──▶ answer (motion::NumericIkResult)
///   q_seed (n, rad)          ──▶ │ NumericIkBlock │ ──▶ q (n, rad)
///                                └────────────────┘
///
/// X_RF is the target pose of the chain's tip frame F in its root frame R. The answer's q is
/// always finite and within the limits (the best attempt when the status is not solved: check
/// answer.ok()); q is that, except that a solution refused by the optional validity filter (e.g. a
/// collision check) is reported as not ok with the reason and q is the seed. Computed on demand
/// and cached until an input changes. Solve is deterministic (seeded restarts).
class NumericIkBlock final : public systems::LeafSystem {
 public:
  /// Says whether a joint solution may be used (true = accept).
  using Filter = std::function<bool(const Eigen::VectorXd& q)>;

  explicit NumericIkBlock(motion::NumericIkSolver solver, Filter filter = nullptr);

  const motion::NumericIkSolver& solver() const { return solver_; }
  int num_joints() const { return solver_.num_joints(); }

 private:
  void CalcAnswer(const systems::Context& context, motion::NumericIkResult* answer) const;
  void CalcQ(const systems::Context& context, Eigen::VectorXd* q) const;

  motion::NumericIkSolver solver_;
  Filter filter_;
};

}  // namespace tracepick::pick
