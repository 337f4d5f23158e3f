#pragma once

#include <string>

namespace tracepick::systems {

/// Why Simulator::Initialize or AdvanceTo returned. (A failed event throws instead.)
struct SimulatorStatus {
  enum class Reason {
    kReachedBoundaryTime,          ///< time reached the requested boundary
    kReachedTerminationCondition,  ///< an event handler or the monitor asked to stop
  };

  Reason reason{Reason::kReachedBoundaryTime};
  double time{0.0};          ///< simulation time when it returned
  std::string system_path;   ///< who asked to stop ("" for the monitor)
  std::string message;       ///< their message

  bool reached_termination() const { return reason == Reason::kReachedTerminationCondition; }
};

}  // namespace tracepick::systems
