#pragma once

#include <string>

/// URScript programs the driver sends over the secondary interface (port 30002).
namespace tracepick::hardware {

struct ServoScriptOptions {
  double control_period{0.002};    ///< s, servoj's t (one controller cycle: 0.002 e-Series, 0.008 CB3)
  double lookahead_time{0.1};      ///< s, servoj smoothing (0.03 - 0.2)
  double gain{300.0};              ///< servoj proportional gain (100 - 2000)
  double stop_deceleration{2.0};   ///< rad/s^2 for stopj
  /// input_double_register_<base>..<base+5>: the joint targets (servo and movej);
  /// <base+6>, <base+7>: movej's v (rad/s) and a (rad/s^2).
  int double_register_base{0};
  /// input_int_register_<n>: the command sequence; <n+1>: the motion mode (0: servo streaming,
  /// k > 0: movej number k to the target registers).
  int sequence_register{0};
  int stalled_cycles{3};           ///< script-side watchdog: stop when the sequence stalls this long
};

/// The motion program: waits for the first new sequence number, then once per controller cycle
/// reads the mode register. Mode 0: servoj to the six register targets. Mode k > 0 (a new k):
/// a movej to the target registers with the v and a registers, run in a URScript thread so the
/// main loop keeps watching; once that movej arrived the arm is at rest and the program waits
/// (no stall watchdog: nothing moves) until the driver streams again. A negative sequence (the
/// driver's stop request), or a sequence that does not advance for `stalled_cycles` cycles while
/// streaming or during a movej, kills the movej and ends the program with stopj. This keeps the
/// arm safe even when the client dies without a word (the script does not need the client).
/// Throws std::invalid_argument naming an option outside its range.
std::string GenerateServoScript(const ServoScriptOptions& options);
/// A program that only stops: sending it replaces whatever program runs.
std::string GenerateStopScript(double deceleration);

}  // namespace tracepick::hardware
