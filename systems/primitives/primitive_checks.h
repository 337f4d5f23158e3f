#pragma once

// Constructor-argument checks shared by the primitives. Each throws std::logic_error whose message
// starts with the class name and shows the bad value, so a wrong block in a big diagram is found
// from the message alone.

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tracepick::systems::internal {

/// "%.9g" text of a number (to_string would print 1e-9 as 0.000000).
inline std::string NumberText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

[[noreturn]] inline void ThrowBadArgument(const char* class_name, const std::string& problem) {
  throw std::logic_error(std::string(class_name) + ": " + problem);
}

/// A vector size (`what`, e.g. "size") must be >= 1.
inline void CheckPositiveSize(const char* class_name, const char* what, int size) {
  if (size < 1) ThrowBadArgument(class_name, std::string(what) + " must be >= 1, got " + std::to_string(size));
}

inline void CheckPeriod(const char* class_name, const char* what, double period) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    ThrowBadArgument(class_name, std::string(what) + " must be positive and finite, got " + NumberText(period));
  }
}

inline void CheckOffset(const char* class_name, double offset) {
  if (!(offset >= 0.0) || !std::isfinite(offset)) {
    ThrowBadArgument(class_name, "the offset must be finite and >= 0, got " + NumberText(offset));
  }
}

}  // namespace tracepick::systems::internal
