#pragma once

#include <chrono>
#include <functional>

namespace tracepick::hardware {

/// Seconds on a monotonic clock. Drivers take one so tests step time explicitly.
using Clock = std::function<double()>;

inline Clock SteadyClock() {
  return [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
}

}  // namespace tracepick::hardware
