# Servo example configuration (tracepick demo --config examples/servo/servo.yaml).
# Every key is optional: a missing key keeps the default shown here. Unknown keys, values of the
# wrong type (strings, lists, quoted numbers) and out-of-range values are errors.
# Units are SI throughout.

plant:                      # a mass on a spring with a damper: m x'' + c x' + k x = F
  mass: 1.0                 # m, kg (> 0)
  stiffness: 20.0           # k, N/m (>= 0)
  damping: 1.0              # c, N*s/m (>= 0); here lightly damped (zeta = 0.11)
  initial_position: 0.0     # x(0), m; the step goes from here to `setpoint`
  initial_velocity: 0.0     # v(0), m/s

controller:                 # discrete PID on error = setpoint - position; the defaults place the
                            # closed-loop poles at w = 20 rad/s, zeta = 0.8 (see servo_config.h)
  kp: 400.0                 # proportional gain, N/m (>= 0)
  ki: 250.0                 # integral gain, N/(m*s) (>= 0); held while saturated (anti-windup)
  kd: 32.0                  # derivative gain, N*s/m (>= 0); acts on the measured position only
  derivative_filter: 0.002  # time constant of the derivative's low-pass filter, s (>= 0; 0 = none)
  u_max: 20.0               # force saturation, N (> 0; .inf for none)

period: 0.001               # sample period of plant and controller, s (> 0)
setpoint: 0.1               # step target, m (must differ from plant.initial_position)
duration: 1.0               # simulated time per run, s (>= period)

monte_carlo:                # what `tracepick demo` randomizes and calls a success
  parameter_uncertainty: 0.2  # each of mass, stiffness, damping uniform in nominal*(1 +- this), [0, 1)
  max_overshoot_pct: 1.0      # success: settled (2 % band) within `duration` and overshoot below
                              # this, % (a positioning spec: overshooting into a bin wall is a hit)
