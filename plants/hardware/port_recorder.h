#pragma once

#include <fstream>
#include <memory>
#include <mutex>
#include <string>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::hardware {

/// Records the hardware plant's measured ports, and the diagram's commands to it, to a
/// JSON-lines log, one object per `period` (the format: port_log.h):
///
///   {"t": 0.002, "joint_position": [6], "joint_velocity": [6], "X_R_tcp": [16, column-major],
///    "gripper_state": {...}, "fault": {"active": false, "source": "", "message": "", "time": 0},
///    "joint_position_command": [6], "gripper_command": {...}}
///
/// Inputs: joint_position, joint_velocity, X_R_tcp, gripper_state, fault (connect them to the
/// plant outputs of the same names), and joint_position_command, gripper_command (fed from the
/// same source as the plant's inputs; optional: unconnected, the line has no commands, as in
/// format 1). RecordedCell replays a log through the same diagram; camera frames are not
/// logged (record them with the depth replay format).
/// Throws std::runtime_error naming the path when it cannot be opened.
class PortRecorder final : public systems::LeafSystem {
 public:
  /// `append`: add to an existing log (a run's later cycles) instead of replacing it.
  PortRecorder(const std::string& path, double period, bool append = false);
  const std::string& path() const { return path_; }
  /// Flushes the file (also done by the destructor).
  void Flush() const;

 private:
  systems::EventStatus Write(const systems::Context& context) const;
  std::string path_;
  mutable std::mutex mutex_;
  std::unique_ptr<std::ofstream> out_;
};

}  // namespace tracepick::hardware
