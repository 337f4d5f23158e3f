#pragma once

#include <string>
#include <vector>

namespace tracepick::hardware {

/// A status register: SI value = raw (uint16) * scale.
struct StatusRegister {
  int address{-1};  ///< -1: not provided by this gripper
  double scale{1.0};
};

/// Where a Modbus gripper keeps the goal fields of thesis table 4.2 and its status. Goal
/// registers (holding registers, written) carry the table's units directly: booleans 0/1,
/// speed mm/s, force N, distance mm, strength 0-255, pad 0/1/2 (L/M/S).
struct GripperRegisterMap {
  int inside_grip{0};
  int outside_grip{1};
  int speed_mm_s{2};
  int force_n{3};
  int distance_mm{4};
  int activate_module{5};
  int module_strength{6};
  int pad{7};
  int goal_sequence{8};  ///< incremented after every new goal (-1: none), so the gripper sees it once

  bool status_in_input_registers{true};  ///< function 0x04; false: holding registers (0x03)
  StatusRegister jaw_width{100, 1e-4};   ///< m per count (0.1 mm)
  StatusRegister jaw_force{101, 0.1};    ///< N per count
  StatusRegister vacuum_level{102, 1e-3};  ///< 0 - 1 per count (per mille)
  StatusRegister object_detected{103, 1.0};
  /// Seal hysteresis on the vacuum level: sealed from >= sealed_on until it falls below sealed_off.
  double sealed_on{0.6};
  double sealed_off{0.4};

  /// The goal addresses in field order (inside_grip ... pad, then goal_sequence when used).
  std::vector<int> GoalAddresses() const;
  /// Throws std::invalid_argument naming the field: an address outside 0-65535 or used twice
  /// among the goal or the status fields, a zero scale, or sealed_off > sealed_on.
  void Validate() const;
};

}  // namespace tracepick::hardware
