#pragma once

#include <string>

namespace tracepick::hardware {

/// A latched fault of the hardware plant (its `fault` output port). Once active it stays so,
/// and no motion is commanded, until an explicit reset.
struct HardwareFault {
  bool active{false};
  std::string source;   ///< "robot", "gripper", "camera", "limits", "watchdog"
  std::string message;  ///< what happened, with the values involved
  double time{0.0};     ///< s, clock time when it was latched
  bool operator==(const HardwareFault& o) const {
    return active == o.active && source == o.source && message == o.message && time == o.time;
  }
};

}  // namespace tracepick::hardware
