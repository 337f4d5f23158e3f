#pragma once

#include <string>

/// URScript programs the driver sends over the secondary interface (port 30002).
namespace tracepick::hardware {

struct ServoScriptOptions {
  double control_period{0.002};    ///< s, servoj's t (one controller cycle: 0.002 e-Series, 0.008 CB3)
  double lookahead_time{0.1};      ///< s, servoj smoothing (0.03 - 0.2)
  double gain{300.0};              ///< servoj proportional gain (100 - 2000)
  double stop_deceleration{2.0};   ///< rad/s^2 for stopj
  int double_register_base{0};     ///< targets in input_double_register_<base>..<base+5>
  int sequence_register{0};        ///< input_int_register_<n>: the command sequence
  int stalled_cycles{3};           ///< script-side watchdog: stop when the sequence stalls this long
};

/// The streaming program: waits for the first new sequence number, then once per controller
/// cycle servoj's to the six register targets; a negative sequence (the driver's stop request) or
/// a sequence that does not advance for `stalled_cycles` cycles ends it with stopj. This keeps
/// the arm safe even when the client dies without a word (the script does not need the client).
/// Throws std::invalid_argument naming an option outside its range.
std::string GenerateServoScript(const ServoScriptOptions& options);
/// A program that only stops: sending it replaces whatever program runs.
std::string GenerateStopScript(double deceleration);

}  // namespace tracepick::hardware
