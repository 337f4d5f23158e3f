#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::examples {

/// Gains of a PidController. All finite and >= 0.
struct PidGains {
  double kp{0.0};  ///< proportional gain (command units per error unit, e.g. N/m)
  double ki{0.0};  ///< integral gain (per error unit per second, e.g. N/(m·s))
  double kd{0.0};  ///< derivative gain (per error unit per second^-1, e.g. N·s/m)
  /// Time constant (s) of the first-order low-pass filter on the derivative; 0 = no filter.
  double derivative_filter_s{0.0};
};

/// A discrete PID controller sampled every `period` seconds (offset 0) on
/// error = setpoint − measurement, as a real servo drive computes it:
///
///  - Derivative on measurement: D = −kd · d(measurement)/dt through a first-order filter
///    (backward Euler: D[k] = a D[k−1] − kd (y[k] − y[k−1]) / (Tf + h), a = Tf / (Tf + h)),
///    so a setpoint step gives no derivative kick. The first sample only primes y[k−1].
///  - Saturation: the command is clamped to ±u_max.
///  - Anti-windup by conditional integration: the integral (backward Euler, I += e h) is held
///    while the unclamped command with the integral so far is at or beyond ±u_max and the error
///    would push it further out. The integral then stays bounded during a long saturation (it
///    passes the limit by at most one step, ki e h) and the command leaves the limit as soon as
///    the error changes sign, instead of unwinding a huge integral first.
///
/// Ports: inputs "setpoint" and "measurement" (size 1, same units); output "command" (size 1).
///
/// The command is computed in the periodic update and held in the discrete state; the output
/// depends on that state only. So the controller has no direct feedthrough and a loop with a
/// plant that has none either needs no algebraic-loop solver. The price is a one-sample delay
/// (the command computed from the measurement at t is output from the next step on), the same
/// computation delay a real controller has. The command is 0 before the first sample.
class PidController final : public systems::LeafSystem {
 public:
  /// Layout of the discrete state (group 0).
  enum StateIndex : int {
    kIntegral = 0,             ///< ∫ error dt (error units · s)
    kPreviousMeasurement = 1,  ///< y[k−1]
    kDerivative = 2,           ///< filtered derivative term D[k−1] (command units)
    kCommand = 3,              ///< the held command
    kPrimed = 4,               ///< 1 once a measurement has been seen, else 0
    kStateSize = 5,
  };

  /// Throws std::logic_error (naming the class and the bad value) unless every gain and the
  /// filter time constant are finite and >= 0, the period is positive and finite and u_max is
  /// positive (+infinity means no saturation).
  PidController(const PidGains& gains, double period, double u_max);

  const PidGains& gains() const { return gains_; }
  double period() const { return period_; }
  double u_max() const { return u_max_; }

  /// The integral of the error in this controller's context.
  double GetIntegral(const systems::Context& context) const;

 private:
  void Update(const systems::Context& context, systems::DiscreteValues* next) const;

  PidGains gains_;
  double period_;
  double u_max_;
};

}  // namespace tracepick::examples
