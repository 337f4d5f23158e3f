#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tracepick/plants/hardware/hardware_fault.h"
#include "tracepick/plants/plant_ports.h"

/// The port recorder's log (PortRecorder writes it, RecordedCell replays it): JSON lines, one
/// object per control period, in time order (equal times are allowed: a run's next cycle
/// starts a new diagram whose initialization writes a line at the time the previous one
/// ended). Format 2 adds the diagram's commands to format 1's measured ports:
///
///   {"t": 0.002,                                    s, plant time
///    "joint_position": [6], "joint_velocity": [6],  rad, rad/s (measured)
///    "X_R_tcp": [16, column-major],                 FK of joint_position (not read back)
///    "gripper_state": {jaw_width_m, jaw_force_n, object_detected, vacuum_on, sealed,
///                      vacuum_level, pad},
///    "fault": {active, source, message, time},
///    "joint_position_command": [6],                 format 2: rad, the diagram's target
///    "gripper_command": {inside_grip, outside_grip, speed_mm_s, force_n, distance_mm,
///                        activate_module, module_strength, pad}}   format 2
///
/// A format 1 line (no commands) still reads; its commands are absent.
namespace tracepick::hardware {

struct PortLogLine {
  double t{0.0};
  plants::ArmVector q{plants::ArmVector::Zero()};
  plants::ArmVector qd{plants::ArmVector::Zero()};
  plants::GripperState gripper;
  HardwareFault fault;
  std::optional<plants::ArmVector> q_command;
  std::optional<plants::GripperCommand> gripper_command;
};

/// Reads a whole log. Throws std::runtime_error naming the path and, for a bad line, its
/// number and what is wrong: a missing file, an empty log, malformed JSON, a missing or
/// mistyped field, a vector of the wrong size, a non-finite number, time going backwards.
std::vector<PortLogLine> LoadPortLog(const std::string& path);
/// One line (`where` names it in errors, e.g. "ports.jsonl:12").
PortLogLine ParsePortLogLine(const std::string& text, const std::string& where);

}  // namespace tracepick::hardware
