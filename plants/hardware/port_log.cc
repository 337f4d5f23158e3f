#include "tracepick/plants/hardware/port_log.h"

#include "tracepick/plants/hardware/port_log_json_impl.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tracepick::hardware {
namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& what) { throw std::runtime_error(where + ": " + what); }

const nlohmann::json& Field(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) Fail(where, std::string("missing field '") + key + "'");
  return *it;
}

double Number(const nlohmann::json& j, const std::string& name, const std::string& where) {
  if (!j.is_number()) Fail(where, "'" + name + "' is not a number: " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) Fail(where, "'" + name + "' is not finite");
  return v;
}

bool Bool(const nlohmann::json& j, const char* key, const std::string& name, const std::string& where) {
  const nlohmann::json& v = Field(j, key, where);
  if (!v.is_boolean()) Fail(where, "'" + name + "." + key + "' is not true/false: " + v.dump());
  return v.get<bool>();
}

int Int(const nlohmann::json& j, const char* key, const std::string& name, const std::string& where) {
  const nlohmann::json& v = Field(j, key, where);
  if (!v.is_number_integer()) Fail(where, "'" + name + "." + key + "' is not an integer: " + v.dump());
  return v.get<int>();
}

plants::ArmVector Arm(const nlohmann::json& j, const char* key, const std::string& where) {
  const nlohmann::json& v = Field(j, key, where);
  if (!v.is_array() || v.size() != 6)
    Fail(where, std::string("'") + key + "' must be an array of 6 numbers, got " +
                    (v.is_array() ? std::to_string(v.size()) + " entries" : v.dump()));
  plants::ArmVector q;
  for (int i = 0; i < 6; ++i) q[i] = Number(v[static_cast<std::size_t>(i)], std::string(key) + "[" + std::to_string(i) + "]", where);
  return q;
}

plants::PadSize Pad(const nlohmann::json& j, const std::string& name, const std::string& where) {
  const nlohmann::json& v = Field(j, "pad", where);
  if (!v.is_string()) Fail(where, "'" + name + ".pad' is not text: " + v.dump());
  try {
    return plants::ParsePadSize(v.get<std::string>());
  } catch (const std::exception& e) {
    Fail(where, "'" + name + ".pad': " + e.what());
  }
}

}  // namespace

namespace internal {

nlohmann::json GripperStateToJson(const plants::GripperState& g) {
  return {{"jaw_width_m", g.jaw_width_m}, {"jaw_force_n", g.jaw_force_n}, {"object_detected", g.object_detected},
          {"vacuum_on", g.vacuum_on},     {"sealed", g.sealed},           {"vacuum_level", g.vacuum_level},
          {"pad", plants::PadName(g.pad)}};
}

nlohmann::json GripperCommandToJson(const plants::GripperCommand& c) {
  return {{"inside_grip", c.inside_grip},         {"outside_grip", c.outside_grip},
          {"speed_mm_s", c.speed_mm_s},           {"force_n", c.force_n},
          {"distance_mm", c.distance_mm},         {"activate_module", c.activate_module},
          {"module_strength", c.module_strength}, {"pad", plants::PadName(c.pad)}};
}

}  // namespace internal

PortLogLine ParsePortLogLine(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    Fail(where, std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) Fail(where, "not a JSON object");
  PortLogLine line;
  line.t = Number(Field(j, "t", where), "t", where);
  line.q = Arm(j, "joint_position", where);
  line.qd = Arm(j, "joint_velocity", where);
  const nlohmann::json& g = Field(j, "gripper_state", where);
  if (!g.is_object()) Fail(where, "'gripper_state' is not an object");
  line.gripper.jaw_width_m = Number(Field(g, "jaw_width_m", where), "gripper_state.jaw_width_m", where);
  line.gripper.jaw_force_n = Number(Field(g, "jaw_force_n", where), "gripper_state.jaw_force_n", where);
  line.gripper.object_detected = Bool(g, "object_detected", "gripper_state", where);
  line.gripper.vacuum_on = Bool(g, "vacuum_on", "gripper_state", where);
  line.gripper.sealed = Bool(g, "sealed", "gripper_state", where);
  line.gripper.vacuum_level = Number(Field(g, "vacuum_level", where), "gripper_state.vacuum_level", where);
  line.gripper.pad = Pad(g, "gripper_state", where);
  const nlohmann::json& f = Field(j, "fault", where);
  if (!f.is_object()) Fail(where, "'fault' is not an object");
  line.fault.active = Bool(f, "active", "fault", where);
  const nlohmann::json& source = Field(f, "source", where);
  const nlohmann::json& message = Field(f, "message", where);
  if (!source.is_string() || !message.is_string()) Fail(where, "'fault.source' / 'fault.message' must be text");
  line.fault.source = source.get<std::string>();
  line.fault.message = message.get<std::string>();
  line.fault.time = Number(Field(f, "time", where), "fault.time", where);
  if (j.contains("joint_position_command")) line.q_command = Arm(j, "joint_position_command", where);
  if (j.contains("gripper_command")) {
    const nlohmann::json& c = j["gripper_command"];
    if (!c.is_object()) Fail(where, "'gripper_command' is not an object");
    plants::GripperCommand cmd;
    cmd.inside_grip = Bool(c, "inside_grip", "gripper_command", where);
    cmd.outside_grip = Bool(c, "outside_grip", "gripper_command", where);
    cmd.speed_mm_s = Int(c, "speed_mm_s", "gripper_command", where);
    cmd.force_n = Int(c, "force_n", "gripper_command", where);
    cmd.distance_mm = Int(c, "distance_mm", "gripper_command", where);
    cmd.activate_module = Bool(c, "activate_module", "gripper_command", where);
    cmd.module_strength = Int(c, "module_strength", "gripper_command", where);
    cmd.pad = Pad(c, "gripper_command", where);
    try {
      cmd.Validate();  // the table-4.2 ranges: a log never replays a goal no gripper accepts
    } catch (const std::exception& e) {
      Fail(where, std::string("gripper_command: ") + e.what());
    }
    line.gripper_command = cmd;
  }
  return line;
}

std::vector<PortLogLine> LoadPortLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the port log");
  std::vector<PortLogLine> lines;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;  // a trailing blank line
    const std::string where = path + ":" + std::to_string(number);
    PortLogLine line = ParsePortLogLine(text, where);
    if (!lines.empty() && line.t < lines.back().t) {
      std::ostringstream s;
      s.precision(12);
      s << "time goes backwards: t = " << line.t << " s after " << lines.back().t << " s";
      Fail(where, s.str());
    }
    const bool commands = line.q_command.has_value();
    if (!lines.empty() && commands != lines.front().q_command.has_value())
      Fail(where, "mixes lines with and without joint_position_command (format 1 and 2)");
    if (commands != line.gripper_command.has_value())
      Fail(where, "has one of joint_position_command and gripper_command without the other (format 2 logs both)");
    lines.push_back(std::move(line));
  }
  if (lines.empty()) throw std::runtime_error(path + ": the port log has no lines");
  return lines;
}

}  // namespace tracepick::hardware
