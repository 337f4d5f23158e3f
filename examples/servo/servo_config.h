#pragma once

#include <string>

#include "tracepick/examples/servo/mass_spring_damper_plant.h"
#include "tracepick/examples/servo/pid_controller.h"

namespace tracepick::examples {

/// Everything that defines the servo example: plant, controller, timing, and what the
/// Monte-Carlo evaluation randomizes and calls a success. examples/servo/servo.yaml documents
/// every key.
///
/// The default gains come from pole placement on the nominal plant: closed-loop poles
/// (s + z)(s² + 2ζω s + ω²) with ω = 20 rad/s, ζ = 0.8, and the real pole z = k / (2ζωm) placed
/// on the PI zero ki / kp so that it cancels out of the setpoint response:
/// kp = m ω², ki = z kp, kd = m (z + 2ζω) − c. The step then has no overshoot on the nominal plant,
/// whatever its size; the Monte-Carlo spread of the plant (±20 %) breaks the cancellation and a
/// few percent of the trials overshoot by more than the 1 % limit.
///
/// YAML layout (every key optional; missing keys keep their defaults):
///   plant:       {mass, stiffness, damping, initial_position, initial_velocity}
///   controller:  {kp, ki, kd, derivative_filter, u_max}
///   period, setpoint, duration
///   monte_carlo: {parameter_uncertainty, max_overshoot_pct}
/// Loading is strict: an unknown key, a value of the wrong type (a string, a list, a quoted
/// number, nothing) or an out-of-range value throws std::runtime_error naming the file, the
/// line, the key ("plant.mass") and the problem.
struct ServoConfig {
  MassSpringDamperParameters plant{1.0, 20.0, 1.0};
  double initial_position{0.0};  ///< m
  double initial_velocity{0.0};  ///< m/s
  PidGains gains{400.0, 250.0, 32.0, 0.002};
  double u_max{20.0};       ///< N, saturation of the force command
  double period{0.001};     ///< s, sample period of plant and controller
  double setpoint{0.1};     ///< m, the step target (the step starts at t = 0 from initial_position)
  double duration{1.0};     ///< s, simulated time per run
  double parameter_uncertainty{0.2};  ///< Monte-Carlo: mass, stiffness, damping within ±this (relative)
  double max_overshoot_pct{1.0};      ///< Monte-Carlo success: overshoot below this (%)

  /// Parses YAML text; `source` names it in error messages (a file name, or "<string>").
  static ServoConfig FromYaml(const std::string& yaml, const std::string& source = "<string>");
  /// Reads and parses a YAML file (std::runtime_error naming the file if it cannot be read).
  static ServoConfig FromYamlFile(const std::string& path);

  /// Checks every value and the relations between them (std::runtime_error naming the key).
  void Validate() const;
};

}  // namespace tracepick::examples
