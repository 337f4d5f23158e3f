#include "tracepick/systems/motion/trajectory/double_s_profile.h"

#include <algorithm>
#include <cmath>

#include "tracepick/systems/motion/trajectory/trajectory_checks.h"

namespace tracepick::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

void CheckArguments(const char* where, double distance, double max_velocity, double max_acceleration,
                    double max_jerk) {
  internal::CheckFinite(where, "distance", distance);
  internal::CheckPositiveFinite(where, "max_velocity", max_velocity);
  internal::CheckPositiveFinite(where, "max_acceleration", max_acceleration);
  internal::CheckPositiveFinite(where, "max_jerk", max_jerk);
}

// The root u in (0, duration / 4] of 2 u³ - T u² + c = 0 (c > 0): the jerk time of a profile that
// never reaches max_acceleration, covers c * max_jerk in exactly T and cruises for T - 4 u >= 0.
// h(u) = 2 u³ - T u² + c falls on (0, T / 3) and this is its first positive root, so Newton from
// a close start converges monotonically fast.
double JerkTimeForDuration(double T, double c) {
  const double y = 54.0 * (c / T) / (T * T);  // 54 c / T³, in (0, 54 / 32]
  double u;
  if (y < 1e-4) {
    // Long duration for the distance: T u² ~ c. The trigonometric root below would lose the
    // small root to cancellation here; one fixed-point step of u = sqrt((c + 2 u³) / T) is close.
    u = std::sqrt(c / T);
    u = std::sqrt((c + 2.0 * u * u * u) / T);
  } else {
    // Trigonometric (Viete) root of the three real ones: u_k = T/6 (1 + 2 cos((phi - 2 pi k)/3)),
    // k = 1 is the middle root, the smallest positive one.
    const double phi = std::acos(std::clamp(1.0 - y, -1.0, 1.0));
    u = T / 6.0 * (1.0 + 2.0 * std::cos((phi - 2.0 * kPi) / 3.0));
  }
  for (int i = 0; i < 3; ++i) {
    const double h = (2.0 * u - T) * u * u + c;
    const double dh = 2.0 * u * (3.0 * u - T);
    if (!(dh < 0.0)) break;  // u = 0 after an underflow: nothing to polish
    const double next = u - h / dh;
    if (!(next > 0.0) || next > 0.25 * T) break;
    u = next;
  }
  return std::clamp(u, 0.0, 0.25 * T);
}

}  // namespace

DoubleSProfile DoubleSProfile::FromPeakVelocity(double distance, double velocity, double max_acceleration,
                                                double max_jerk, double sign, double duration) {
  DoubleSProfile profile;
  profile.sign_ = sign;
  profile.distance_ = distance;
  if (!(velocity > 0.0)) {
    // Zero distance, or one so small that the velocity underflowed: a step at t = 0.
    return profile;
  }
  profile.velocity_ = velocity;
  profile.jerk_ = max_jerk;
  if (velocity >= max_acceleration * max_acceleration / max_jerk) {
    profile.acceleration_ = max_acceleration;
    profile.jerk_time_ = max_acceleration / max_jerk;
    profile.acceleration_time_ = velocity / max_acceleration + profile.jerk_time_;
  } else {
    profile.jerk_time_ = std::sqrt(velocity / max_jerk);
    profile.acceleration_ = max_jerk * profile.jerk_time_;
    profile.acceleration_time_ = 2.0 * profile.jerk_time_;
  }
  // The acceleration phase covers velocity * t_acc / 2 (its velocity curve is point-symmetric),
  // so the halves meet when distance = v * (t_acc + t_cruise); the velocity was solved for that,
  // so each form of the cruise below is consistent to rounding.
  if (duration > 0.0) {
    profile.cruise_time_ = std::max(0.0, duration - 2.0 * profile.acceleration_time_);
    profile.duration_ = duration;
  } else {
    profile.cruise_time_ = duration < 0.0 ? 0.0 : std::max(0.0, distance / velocity - profile.acceleration_time_);
    profile.duration_ = 2.0 * profile.acceleration_time_ + profile.cruise_time_;
  }
  return profile;
}

DoubleSProfile DoubleSProfile::TimeOptimal(double distance, double max_velocity, double max_acceleration,
                                           double max_jerk) {
  CheckArguments("DoubleSProfile::TimeOptimal", distance, max_velocity, max_acceleration, max_jerk);
  const double sign = distance < 0.0 ? -1.0 : 1.0;
  const double d = std::abs(distance);
  const double a = max_acceleration;
  const double j = max_jerk;
  // Reaching velocity v from rest takes t_acc(v) = v / a + a / j when v >= a² / j (max_acceleration
  // reached), else 2 sqrt(v / j); accelerating and braking cover v * t_acc(v), increasing in v.
  // The optimum cruises at the largest v <= max_velocity with v * t_acc(v) <= d.
  const double v_star = a * a / j;
  const double t_acc_at_max =
      max_velocity >= v_star ? max_velocity / a + a / j : 2.0 * std::sqrt(max_velocity / j);
  if (max_velocity * t_acc_at_max <= d) return FromPeakVelocity(d, max_velocity, a, j, sign, 0.0);
  double velocity;
  if (d >= 2.0 * v_star * (a / j)) {
    // v² + v_star v - a d = 0, positive root without cancellation.
    velocity = 2.0 * a * d / (v_star + std::sqrt(v_star * v_star + 4.0 * a * d));
  } else {
    // 2 v^(3/2) / sqrt(j) = d, written to keep d² from underflowing.
    velocity = std::cbrt(d) * std::cbrt(0.25 * d * j);
  }
  return FromPeakVelocity(d, std::min(velocity, max_velocity), a, j, sign, -1.0);
}

DoubleSProfile DoubleSProfile::WithDuration(double distance, double max_velocity, double max_acceleration,
                                            double max_jerk, double duration) {
  constexpr char kWhere[] = "DoubleSProfile::WithDuration";
  CheckArguments(kWhere, distance, max_velocity, max_acceleration, max_jerk);
  internal::CheckFinite(kWhere, "duration", duration);
  const DoubleSProfile optimal = TimeOptimal(distance, max_velocity, max_acceleration, max_jerk);
  if (duration <= optimal.duration_) {
    internal::CheckNotFasterThanOptimal(kWhere, duration, optimal.duration_, distance);
    return optimal;
  }
  const double d = optimal.distance_;
  if (d == 0.0) return optimal;
  const double a = max_acceleration;
  const double j = max_jerk;
  const double v_star = a * a / j;
  // duration(v) = d / v + t_acc(v) falls strictly as v rises to the optimum's (with cruise >= 0),
  // so there is one v per duration. At v_star the acceleration first reaches its limit.
  double velocity;
  if (optimal.velocity_ > v_star && duration <= d / v_star + 2.0 * a / j) {
    // d / v + v / a + a / j = T  <=>  v² / a - b v + d = 0, b = T - a / j; the smaller root.
    const double b = duration - a / j;
    const double x = 4.0 * d / (a * b * b);
    velocity = 2.0 * (d / b) / (1.0 + std::sqrt(std::max(0.0, 1.0 - x)));
    velocity = std::max(velocity, v_star);
  } else {
    const double u = JerkTimeForDuration(duration, d / j);
    velocity = j * u * u;
  }
  velocity = std::min(velocity, optimal.velocity_);
  return FromPeakVelocity(d, velocity, a, j, optimal.sign_, duration);
}

std::array<double, 7> DoubleSProfile::switch_times() const {
  const double decel_start = acceleration_time_ + cruise_time_;
  return {jerk_time_,
          acceleration_time_ - jerk_time_,
          acceleration_time_,
          decel_start,
          decel_start + jerk_time_,
          duration_ - jerk_time_,
          duration_};
}

ProfileSample DoubleSProfile::EvaluateAcceleration(double t) const {
  ProfileSample s;
  if (t < jerk_time_) {
    s.position = jerk_ * t * t * t / 6.0;
    s.velocity = 0.5 * jerk_ * t * t;
    s.acceleration = jerk_ * t;
    s.jerk = jerk_;
  } else if (t < acceleration_time_ - jerk_time_) {
    const double sigma = t - jerk_time_;
    const double v1 = 0.5 * acceleration_ * jerk_time_;
    s.position = jerk_ * jerk_time_ * jerk_time_ * jerk_time_ / 6.0 + (v1 + 0.5 * acceleration_ * sigma) * sigma;
    s.velocity = v1 + acceleration_ * sigma;
    s.acceleration = acceleration_;
  } else {
    // Jerk down to zero acceleration, measured back from the end of the phase (at most the jerk
    // time: when it is tiny next to the phase, rounding of the switch time must not raise the
    // acceleration above its peak).
    const double rho = std::min(acceleration_time_ - t, jerk_time_);
    s.position = velocity_ * (0.5 * acceleration_time_ - rho) + jerk_ * rho * rho * rho / 6.0;
    s.velocity = velocity_ - 0.5 * jerk_ * rho * rho;
    s.acceleration = jerk_ * rho;
    s.jerk = -jerk_;
  }
  return s;
}

ProfileSample DoubleSProfile::Evaluate(double t) const {
  internal::CheckTime("DoubleSProfile::Evaluate", t);
  ProfileSample s;
  if (!(t > 0.0)) return s;
  if (t >= duration_) {
    s.position = sign_ * distance_;
    return s;
  }
  if (t <= acceleration_time_) {
    s = EvaluateAcceleration(t);
  } else if (t < acceleration_time_ + cruise_time_) {
    s.position = velocity_ * (t - 0.5 * acceleration_time_);
    s.velocity = velocity_;
  } else {
    // Deceleration as the mirror of the acceleration: p(t) = d - P(T - t), so p' = P',
    // p'' = -P'' and p''' = P'''.
    s = EvaluateAcceleration(std::min(duration_ - t, acceleration_time_));
    s.position = distance_ - s.position;
    s.acceleration = -s.acceleration;
  }
  s.position *= sign_;
  s.velocity *= sign_;
  s.acceleration *= sign_;
  s.jerk *= sign_;
  return s;
}

}  // namespace tracepick::motion
