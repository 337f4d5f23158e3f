#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::examples {

/// Physical parameters of a mass on a spring with viscous damping: m x'' + c x' + k x = F.
struct MassSpringDamperParameters {
  double mass{1.0};        ///< m, kg (> 0)
  double stiffness{20.0};  ///< k, N/m (>= 0)
  double damping{1.0};     ///< c, N·s/m (>= 0)
};

/// x[k+1] = Ad x[k] + Bd F[k], with x = [position, velocity]: the exact solution of the
/// continuous system at the sample times when the force is held constant over each period.
struct MassSpringDamperDiscretization {
  Eigen::Matrix2d Ad{Eigen::Matrix2d::Identity()};
  Eigen::Vector2d Bd{Eigen::Vector2d::Zero()};
};

/// A mass on a spring with a damper, pushed by a force: the plant of the servo example, and the
/// block to copy when writing a first discrete-time plant.
///
/// Ports: input "force" (N, size 1); outputs "position" (m) and "velocity" (m/s), size 1 each.
/// The outputs copy the discrete state [x, v], so they do not depend on the force (no direct
/// feedthrough): a controller may read them and drive the force without an algebraic loop.
///
/// Every `period` seconds (offset 0) the state advances by the exact zero-order-hold
/// discretization of the continuous LTI system: exp([[A, B], [0, 0]] h) = [[Ad, Bd], [0, 1]].
/// No integrator error, whatever the period.
///
/// Mass, stiffness and damping are numeric parameters (group 0, [m, k, c]) so a Monte-Carlo
/// trial can randomize them. The discretization therefore belongs to the context: it is a cache
/// entry that depends on the parameters only, so it is computed once per context (and again only
/// if the parameters change), not at every step. The constructor computes it for the nominal
/// parameters too, to reject parameters whose discretization is not finite.
///
/// With a relative uncertainty u > 0, SetRandomContext draws each of m, k, c independently and
/// uniformly in nominal · [1 − u, 1 + u] from the trial's generator (never a member RNG).
class MassSpringDamperPlant final : public systems::LeafSystem {
 public:
  /// Indices in numeric parameter group 0.
  static constexpr int kMassIndex = 0;
  static constexpr int kStiffnessIndex = 1;
  static constexpr int kDampingIndex = 2;

  /// Throws std::logic_error (naming the class and the bad value) unless mass > 0,
  /// stiffness >= 0, damping >= 0 (all finite), the period is positive and finite, the initial
  /// state is finite and 0 <= relative_uncertainty < 1.
  MassSpringDamperPlant(const MassSpringDamperParameters& nominal, double period,
                        const Eigen::Vector2d& initial_state = Eigen::Vector2d::Zero(),
                        double relative_uncertainty = 0.0);

  /// The exact ZOH discretization of `parameters` at `period` (validated as in the constructor).
  static MassSpringDamperDiscretization Discretize(const MassSpringDamperParameters& parameters, double period);

  const MassSpringDamperParameters& nominal_parameters() const { return nominal_; }
  double period() const { return period_; }
  const Eigen::Vector2d& initial_state() const { return initial_state_; }
  double relative_uncertainty() const { return relative_uncertainty_; }

  /// The parameters in `context` (this plant's own context; in a diagram use
  /// Diagram::GetSubsystemContext).
  MassSpringDamperParameters GetParameters(const systems::Context& context) const;
  /// Sets (validated) parameters in this plant's context.
  void SetParameters(systems::Context* context, const MassSpringDamperParameters& parameters) const;
  /// Sets position (m) and velocity (m/s) in this plant's context.
  void SetPositionAndVelocity(systems::Context* context, double position, double velocity) const;
  /// The discretization for the parameters in `context` (cached).
  const MassSpringDamperDiscretization& GetDiscretization(const systems::Context& context) const;

 private:
  void SetRandomParameters(const systems::Context& context, systems::Parameters* parameters,
                           RandomGenerator* generator) const override;
  void Update(const systems::Context& context, systems::DiscreteValues* next) const;
  void CalcPosition(const systems::Context& context, Eigen::VectorXd* position) const;
  void CalcVelocity(const systems::Context& context, Eigen::VectorXd* velocity) const;

  MassSpringDamperParameters nominal_;
  double period_;
  Eigen::Vector2d initial_state_;
  double relative_uncertainty_;
  int discretization_cache_{-1};
};

}  // namespace tracepick::examples
