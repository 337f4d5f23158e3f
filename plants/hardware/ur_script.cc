#include "tracepick/plants/hardware/ur_script.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tracepick::hardware {
namespace {

void CheckRange(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << "URScript servo options: " << field << " = " << value << " is outside [" << lo << ", " << hi << "]";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

std::string GenerateServoScript(const ServoScriptOptions& o) {
  CheckRange("control_period", o.control_period, 0.002, 0.1);
  CheckRange("lookahead_time", o.lookahead_time, 0.03, 0.2);  // servoj's documented range
  CheckRange("gain", o.gain, 100, 2000);
  CheckRange("stop_deceleration", o.stop_deceleration, 0.1, 40);
  CheckRange("double_register_base", o.double_register_base, 0, 42);
  CheckRange("sequence_register", o.sequence_register, 0, 47);
  CheckRange("stalled_cycles", o.stalled_cycles, 1, 1000);
  std::ostringstream s;
  s.precision(12);
  const int seq = o.sequence_register;
  s << "def tracepick_servo():\n"
    << "  textmsg(\"tracepick: servo program started\")\n"
    << "  last = read_input_integer_register(" << seq << ")\n"
    << "  while read_input_integer_register(" << seq << ") == last:\n"
    << "    sync()\n"
    << "  end\n"
    << "  missed = 0\n"
    << "  while True:\n"
    << "    seq = read_input_integer_register(" << seq << ")\n"
    << "    if seq < 0:\n"
    << "      break\n"
    << "    end\n"
    << "    if seq == last:\n"
    << "      missed = missed + 1\n"
    << "      if missed > " << o.stalled_cycles << ":\n"
    << "        textmsg(\"tracepick: command sequence stalled\")\n"
    << "        break\n"
    << "      end\n"
    << "    else:\n"
    << "      missed = 0\n"
    << "      last = seq\n"
    << "    end\n"
    << "    q = [";
  for (int i = 0; i < 6; ++i) s << (i ? ", " : "") << "read_input_float_register(" << o.double_register_base + i << ")";
  s << "]\n"
    << "    servoj(q, 0, 0, " << o.control_period << ", " << o.lookahead_time << ", " << o.gain << ")\n"
    << "  end\n"
    << "  stopj(" << o.stop_deceleration << ")\n"
    << "  textmsg(\"tracepick: servo program stopped\")\n"
    << "end\n";
  return s.str();
}

std::string GenerateStopScript(double deceleration) {
  CheckRange("stop_deceleration", deceleration, 0.1, 40);
  std::ostringstream s;
  s.precision(12);
  s << "def tracepick_stop():\n  stopj(" << deceleration << ")\nend\n";
  return s.str();
}

}  // namespace tracepick::hardware
