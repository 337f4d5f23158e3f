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
  // 8 double registers (targets, movej v and a) and 2 int registers (sequence, mode) of 48.
  CheckRange("double_register_base", o.double_register_base, 0, 40);
  CheckRange("sequence_register", o.sequence_register, 0, 46);
  CheckRange("stalled_cycles", o.stalled_cycles, 1, 1000);
  std::ostringstream s;
  s.precision(12);
  const int seq = o.sequence_register;
  const int mode = o.sequence_register + 1;
  auto targets = [&] {
    std::ostringstream t;
    t << "[";
    for (int i = 0; i < 6; ++i) t << (i ? ", " : "") << "read_input_float_register(" << o.double_register_base + i << ")";
    t << "]";
    return t.str();
  };
  s << "def tracepick_servo():\n"
    << "  textmsg(\"tracepick: servo program started\")\n"
    << "  global movej_q = [0, 0, 0, 0, 0, 0]\n"
    << "  global movej_v = 0.1\n"
    << "  global movej_a = 0.1\n"
    << "  global movej_done = True\n"
    << "  thread tracepick_movej():\n"
    << "    movej(movej_q, a=movej_a, v=movej_v)\n"
    << "    movej_done = True\n"
    << "  end\n"
    << "  movej_id = 0\n"
    << "  movej_thread = 0\n"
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
    << "    mode = read_input_integer_register(" << mode << ")\n"
    << "    at_rest = mode > 0 and mode == movej_id and movej_done\n"
    << "    if seq == last:\n"
    << "      if not at_rest:\n"
    << "        missed = missed + 1\n"
    << "        if missed > " << o.stalled_cycles << ":\n"
    << "          textmsg(\"tracepick: command sequence stalled\")\n"
    << "          break\n"
    << "        end\n"
    << "      end\n"
    << "    else:\n"
    << "      missed = 0\n"
    << "      last = seq\n"
    << "    end\n"
    << "    if mode > 0:\n"
    << "      if mode != movej_id:\n"
    << "        if not movej_done:\n"
    << "          kill movej_thread\n"
    << "        end\n"
    << "        movej_q = " << targets() << "\n"
    << "        movej_v = read_input_float_register(" << o.double_register_base + 6 << ")\n"
    << "        movej_a = read_input_float_register(" << o.double_register_base + 7 << ")\n"
    << "        movej_done = False\n"
    << "        movej_id = mode\n"
    << "        textmsg(\"tracepick: movej\")\n"
    << "        movej_thread = run tracepick_movej()\n"
    << "      end\n"
    << "      sync()\n"
    << "    else:\n"
    << "      if not movej_done:\n"
    << "        kill movej_thread\n"
    << "        movej_done = True\n"
    << "      end\n"
    << "      movej_id = 0\n"
    << "      servoj(" << targets() << ", 0, 0, " << o.control_period << ", " << o.lookahead_time << ", " << o.gain
    << ")\n"
    << "    end\n"
    << "  end\n"
    << "  if not movej_done:\n"
    << "    kill movej_thread\n"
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
