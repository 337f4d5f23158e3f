#pragma once

#include "tracepick/plants/plant_ports.h"

namespace tracepick::hardware {

/// The gripper as the hardware plant sees it (Modbus, or a fake in tests).
class GripperInterface {
 public:
  virtual ~GripperInterface() = default;
  /// Sends a goal (validated first: an invalid one throws std::invalid_argument and sends
  /// nothing). Sending the same goal again is a no-op.
  virtual void Command(const plants::GripperCommand& command) = 0;
  /// Reads the status; throws on a communication failure (timeouts included).
  virtual plants::GripperState Poll() = 0;
};

}  // namespace tracepick::hardware
