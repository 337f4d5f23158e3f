#pragma once

// Argument checks shared by the trajectory code. Each throws std::logic_error whose message starts
// with the function or class name and shows the bad value, so a bad plan request is found from the
// message alone.

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tracepick::motion::internal {

/// "%.17g" text of a number: enough digits to tell a limit of 1 from 1 + 1e-12.
inline std::string NumberText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

[[noreturn]] inline void ThrowBadArgument(const char* where, const std::string& problem) {
  throw std::logic_error(std::string(where) + ": " + problem);
}

/// A limit (`what`, e.g. "max_velocity") must be positive and finite.
inline void CheckPositiveFinite(const char* where, const char* what, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    ThrowBadArgument(where, std::string(what) + " must be positive and finite, got " + NumberText(value));
  }
}

inline void CheckFinite(const char* where, const char* what, double value) {
  if (!std::isfinite(value)) ThrowBadArgument(where, std::string(what) + " must be finite, got " + NumberText(value));
}

/// A re-timed profile cannot be faster than the time-optimal one. A duration up to 1e-12
/// (relative) below the optimum is the rounding of the caller's max() over joints, not a request
/// for an infeasible motion, and is accepted as the optimum.
inline void CheckNotFasterThanOptimal(const char* where, double duration, double optimal_duration,
                                      double distance) {
  constexpr double kDurationSlack = 1e-12;
  if (duration < optimal_duration * (1.0 - kDurationSlack)) {
    ThrowBadArgument(where, "duration " + NumberText(duration) + " is shorter than the minimum " +
                                NumberText(optimal_duration) + " for distance " + NumberText(distance));
  }
}

inline void CheckTime(const char* where, double t) {
  if (std::isnan(t)) ThrowBadArgument(where, "the time is NaN");
}

}  // namespace tracepick::motion::internal
