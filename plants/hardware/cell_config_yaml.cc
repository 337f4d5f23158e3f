#include "tracepick/plants/hardware/cell_config_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tracepick/common/strict_yaml_reader.h"
#include "tracepick/plants/hardware/depth_replay.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::hardware {
namespace {

// Strict reading: unknown keys are errors (a typo would otherwise silently keep a default, on a
// real arm).
using Reader = StrictYamlReader;

}  // namespace

CellHardwareConfig ParseCellConfig(const std::string& text, const std::string& source, const std::string& base_dir) {
  Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  CellHardwareConfig c;
  r.Keys(root, "", {"control_period", "camera_period", "urdf", "robot", "gripper", "camera", "tracepen", "pick_config", "cell"});
  r.Get(root, "control_period", "cell", &c.plant.control_period);
  r.Positive(c.plant.control_period, "control_period");
  r.Get(root, "camera_period", "cell", &c.plant.camera_period);
  r.Get(root, "urdf", "cell", &c.plant.urdf_path);
  c.robot.control_period = c.plant.control_period;

  const YAML::Node robot = root["robot"];
  if (!robot) r.Fail("robot", "missing (a cell needs a robot: host at least)");
  r.Keys(robot, "robot",
         {"host", "rtde_port", "secondary_port", "joint_limits", "missed_state_cycles", "command_timeout",
          "stop_deceleration", "lookahead_time", "servo_gain", "workspace", "background_cycle", "state_wait",
          "double_register_base", "sequence_register", "home", "movej_speed"});
  // Required: the driver's default (127.0.0.1) must never stand in for a forgotten robot address.
  if (!robot["host"]) r.Fail("robot.host", "missing (the robot controller's address)");
  r.Get(robot, "host", "robot", &c.robot.host);
  if (c.robot.host.empty()) r.Fail("robot.host", "is empty");
  r.Get(robot, "rtde_port", "robot", &c.robot.rtde_port);
  r.Get(robot, "secondary_port", "robot", &c.secondary_port);
  r.Get(robot, "joint_limits", "robot", &c.joint_limits);
  r.Get(robot, "missed_state_cycles", "robot", &c.robot.missed_state_cycles);
  r.Get(robot, "command_timeout", "robot", &c.robot.command_timeout);
  r.Positive(c.robot.command_timeout, "robot.command_timeout");
  r.Get(robot, "stop_deceleration", "robot", &c.robot.script.stop_deceleration);
  r.Get(robot, "lookahead_time", "robot", &c.robot.script.lookahead_time);
  r.Get(robot, "servo_gain", "robot", &c.robot.script.gain);
  r.Get(robot, "double_register_base", "robot", &c.robot.script.double_register_base);
  r.Get(robot, "sequence_register", "robot", &c.robot.script.sequence_register);
  r.Get(robot, "background_cycle", "robot", &c.plant.robot_cycles_itself);
  c.robot.state_wait = c.plant.robot_cycles_itself ? 0.0 : c.plant.control_period;
  r.Get(robot, "state_wait", "robot", &c.robot.state_wait);
  try {
    const std::vector<std::string> sets = motion::JointLimits::NamedSetNames();
    if (std::find(sets.begin(), sets.end(), c.joint_limits) == sets.end()) {
      std::string list;
      for (const auto& s : sets) list += (list.empty() ? "" : ", ") + s;
      r.Fail("robot.joint_limits", "unknown set '" + c.joint_limits + "' (known: " + list + ")");
    }
    RobotLimits limits = RobotLimits::FromJointLimits(motion::JointLimits::Named(c.joint_limits));
    limits.workspace_min = c.robot.limits.workspace_min;
    limits.workspace_max = c.robot.limits.workspace_max;
    c.robot.limits = limits;
  } catch (const std::invalid_argument&) {
    throw;
  }
  if (const YAML::Node home = robot["home"]) {
    std::vector<double> q;
    try {
      q = home.as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      r.Fail("robot.home", "expected 6 joint positions in rad, got '" + YAML::Dump(home) + "'");
    }
    if (q.size() != 6) r.Fail("robot.home", "expected 6 joint positions in rad, got " + std::to_string(q.size()));
    plants::ArmVector h;
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite(q[static_cast<std::size_t>(i)])) r.Fail("robot.home", "joint " + std::to_string(i) + " is not finite");
      h[i] = q[static_cast<std::size_t>(i)];
    }
    c.home_q = h;
  }
  r.Get(robot, "movej_speed", "robot", &c.movej_speed);
  if (!(c.movej_speed > 0 && c.movej_speed <= 1))
    r.Fail("robot.movej_speed", std::to_string(c.movej_speed) + " is outside (0, 1] (a fraction of the joint limits)");
  if (const YAML::Node ws = robot["workspace"]) {
    r.Keys(ws, "robot.workspace", {"min", "max"});
    if (ws["min"]) c.robot.limits.workspace_min = r.Vec3(ws["min"], "robot.workspace.min");
    if (ws["max"]) c.robot.limits.workspace_max = r.Vec3(ws["max"], "robot.workspace.max");
  }
  if (c.home_q) {
    for (int i = 0; i < 6; ++i)
      if ((*c.home_q)[i] < c.robot.limits.q_min[i] || (*c.home_q)[i] > c.robot.limits.q_max[i])
        r.Fail("robot.home", "joint " + std::to_string(i) + " = " + std::to_string((*c.home_q)[i]) + " rad is outside the " +
                                 c.joint_limits + " limits [" + std::to_string(c.robot.limits.q_min[i]) + ", " +
                                 std::to_string(c.robot.limits.q_max[i]) + "]");
  }
  try {
    c.robot.limits.Validate();
    ServoScriptOptions script = c.robot.script;
    script.control_period = c.plant.control_period;
    GenerateServoScript(script);  // register numbers, lookahead, gain, deceleration in range
  } catch (const std::invalid_argument& e) {
    r.Fail("robot", e.what());
  }

  if (const YAML::Node g = root["gripper"]) {
    r.Keys(g, "gripper", {"host", "port", "slave_id", "timeout", "goal", "status", "sealed_on", "sealed_off"});
    ModbusGripperConfig gc;
    r.Get(g, "host", "gripper", &gc.host);
    r.Get(g, "port", "gripper", &gc.port);
    r.Get(g, "slave_id", "gripper", &gc.slave_id);
    r.Get(g, "timeout", "gripper", &gc.timeout);
    r.Positive(gc.timeout, "gripper.timeout");
    GripperRegisterMap& m = gc.map;
    if (const YAML::Node goal = g["goal"]) {
      r.Keys(goal, "gripper.goal",
             {"inside_grip", "outside_grip", "speed_mm_s", "force_n", "distance_mm", "activate_module",
              "module_strength", "pad", "goal_sequence"});
      r.Get(goal, "inside_grip", "gripper.goal", &m.inside_grip);
      r.Get(goal, "outside_grip", "gripper.goal", &m.outside_grip);
      r.Get(goal, "speed_mm_s", "gripper.goal", &m.speed_mm_s);
      r.Get(goal, "force_n", "gripper.goal", &m.force_n);
      r.Get(goal, "distance_mm", "gripper.goal", &m.distance_mm);
      r.Get(goal, "activate_module", "gripper.goal", &m.activate_module);
      r.Get(goal, "module_strength", "gripper.goal", &m.module_strength);
      r.Get(goal, "pad", "gripper.goal", &m.pad);
      r.Get(goal, "goal_sequence", "gripper.goal", &m.goal_sequence);
    }
    if (const YAML::Node st = g["status"]) {
      r.Keys(st, "gripper.status", {"registers", "jaw_width", "jaw_force", "vacuum_level", "object_detected"});
      std::string kind = "input";
      r.Get(st, "registers", "gripper.status", &kind);
      if (kind != "input" && kind != "holding") r.Fail("gripper.status.registers", "'" + kind + "' is not input or holding");
      m.status_in_input_registers = kind == "input";
      auto reg = [&](const char* key, StatusRegister* out) {
        if (const YAML::Node n = st[key]) {
          const std::string where = std::string("gripper.status.") + key;
          r.Keys(n, where, {"address", "scale"});
          r.Get(n, "address", where, &out->address);
          r.Get(n, "scale", where, &out->scale);
        }
      };
      reg("jaw_width", &m.jaw_width);
      reg("jaw_force", &m.jaw_force);
      reg("vacuum_level", &m.vacuum_level);
      reg("object_detected", &m.object_detected);
    }
    r.Get(g, "sealed_on", "gripper", &m.sealed_on);
    r.Get(g, "sealed_off", "gripper", &m.sealed_off);
    try {
      m.Validate();
    } catch (const std::invalid_argument& e) {
      r.Fail("gripper", e.what());
    }
    c.gripper = gc;
  }

  if (const YAML::Node cam = root["camera"]) {
    r.Keys(cam, "camera", {"type", "replay", "device"});
    r.Get(cam, "type", "camera", &c.camera_type);
    if (c.camera_type != "none" && c.camera_type != "replay" && c.camera_type != "aravis")
      r.Fail("camera.type", "'" + c.camera_type + "' is not none, replay or aravis");
    r.Get(cam, "replay", "camera", &c.camera_replay);
    r.Get(cam, "device", "camera", &c.camera_aravis_id);
    if (c.camera_type == "replay") {
      if (c.camera_replay.empty()) r.Fail("camera.replay", "missing (the index YAML of the recording)");
      const std::filesystem::path p = c.camera_replay;
      if (p.is_relative()) c.camera_replay = (std::filesystem::path(base_dir) / p).string();
    }
  }
  const auto resolve = [&](std::string* path) {
    if (!path->empty() && std::filesystem::path(*path).is_relative())
      *path = (std::filesystem::path(base_dir) / *path).string();
  };
  if (const YAML::Node pen = root["tracepen"]) {
    TracePenConfig& t = c.tracepen;
    r.Keys(pen, "tracepen", {"source", "address", "port", "replay", "calibration", "timeout", "poll_period"});
    r.Get(pen, "source", "tracepen", &t.source);
    if (t.source != "none" && t.source != "udp" && t.source != "replay")
      r.Fail("tracepen.source", "'" + t.source + "' is not none, udp or replay");
    // Keys of the other source are mistakes (a replay file under source: udp would be ignored).
    const std::set<std::string> udp_only{"address", "port", "poll_period"};
    for (const auto& kv : pen) {
      const std::string k = kv.first.as<std::string>();
      if (t.source != "udp" && udp_only.count(k)) r.Fail("tracepen." + k, "only with source: udp (source is " + t.source + ")");
      if (t.source != "replay" && k == "replay") r.Fail("tracepen.replay", "only with source: replay (source is " + t.source + ")");
    }
    r.Get(pen, "address", "tracepen", &t.address);
    r.Get(pen, "port", "tracepen", &t.port);
    r.Get(pen, "replay", "tracepen", &t.replay);
    r.Get(pen, "calibration", "tracepen", &t.calibration);
    r.Get(pen, "timeout", "tracepen", &t.timeout);
    r.Get(pen, "poll_period", "tracepen", &t.poll_period);
    r.Positive(t.timeout, "tracepen.timeout");
    r.Positive(t.poll_period, "tracepen.poll_period");
    if (t.source == "udp") {
      if (!pen["port"]) r.Fail("tracepen.port", "missing (the UDP port the TracePen bridge sends to)");
      if (t.port < 1 || t.port > 65535) r.Fail("tracepen.port", std::to_string(t.port) + " is not a UDP port (1-65535)");
      if (t.address.empty()) r.Fail("tracepen.address", "is empty");
    }
    if (t.source == "replay" && t.replay.empty()) r.Fail("tracepen.replay", "missing (the pen recording, CSV or JSON lines)");
    if (t.source != "none" && t.calibration.empty())
      r.Fail("tracepen.calibration", "missing (the X_RP JSON of `tracepick calibrate tracepen`)");
    resolve(&t.replay);
    resolve(&t.calibration);
  }
  if (const YAML::Node cell = root["cell"]) {
    // Each value replaces the simulated cell's default; metres, radians, in R.
    r.Keys(cell, "cell", {"table", "bin"});
    bullet::CellConfig& g = c.geometry;
    c.has_geometry = true;
    if (const YAML::Node t = cell["table"]) {
      r.Keys(t, "cell.table", {"size", "centre_xy"});
      r.GetVec3(t, "size", "cell.table", &g.table.size);
      if (const YAML::Node xy = t["centre_xy"]) {
        std::vector<double> v;
        try {
          v = xy.as<std::vector<double>>();
        } catch (const YAML::Exception&) {
          r.Fail("cell.table.centre_xy", "expected [x, y]");
        }
        if (v.size() != 2) r.Fail("cell.table.centre_xy", "expected 2 numbers, got " + std::to_string(v.size()) + " ([x, y])");
        g.table.centre_xy = Eigen::Vector2d(v[0], v[1]);
      }
      for (int i = 0; i < 3; ++i) r.Positive(g.table.size[i], "cell.table.size[" + std::to_string(i) + "]");
    }
    if (const YAML::Node b = cell["bin"]) {
      r.Keys(b, "cell.bin", {"inner_size", "wall_thickness", "position", "rpy"});
      r.GetVec3(b, "inner_size", "cell.bin", &g.bin.inner_size);
      r.Get(b, "wall_thickness", "cell.bin", &g.bin.wall_thickness);
      Eigen::Vector3d p = g.bin.X_RB.translation(), rpy = Eigen::Vector3d::Zero();
      r.GetVec3(b, "position", "cell.bin", &p);
      r.GetVec3(b, "rpy", "cell.bin", &rpy);
      for (int i = 0; i < 3; ++i) {
        r.Positive(g.bin.inner_size[i], "cell.bin.inner_size[" + std::to_string(i) + "]");
        if (!std::isfinite(p[i]) || !std::isfinite(rpy[i])) r.Fail("cell.bin", "position / rpy must be finite");
      }
      r.Positive(g.bin.wall_thickness, "cell.bin.wall_thickness");
      // Bin frame B: origin at the centre of the inner floor surface, z up; rpy = roll-pitch-yaw (x-y-z fixed axes).
      g.bin.X_RB = Eigen::Translation3d(p) * Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
    }
  }
  r.Get(root, "pick_config", "cell", &c.pick_config);
  resolve(&c.pick_config);
  if (!c.plant.urdf_path.empty()) {
    const std::filesystem::path p = c.plant.urdf_path;
    if (p.is_relative()) c.plant.urdf_path = motion::FindModelFile(c.plant.urdf_path);
  }
  return c;
}

CellHardwareConfig LoadCellConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the cell config");
  std::stringstream s;
  s << in.rdbuf();
  return ParseCellConfig(s.str(), path, std::filesystem::path(path).parent_path().string());
}

std::unique_ptr<HardwarePlant> HardwareDrivers::MakePlant() const {
  return std::make_unique<HardwarePlant>(options, robot, gripper, camera);
}

HardwareDrivers ConnectHardwareDrivers(const CellHardwareConfig& config) {
  auto secondary = std::make_shared<SecondaryInterface>(config.robot.host, config.secondary_port, config.robot.io_timeout);
  UrDriverConfig rc = config.robot;
  // The workspace box is checked on the jaw TCP (FK of the commanded joints).
  HardwarePlantOptions options = config.plant;
  std::shared_ptr<DepthCameraInterface> camera;
  if (config.camera_type == "replay") camera = std::make_shared<DepthReplaySource>(config.camera_replay);
  if (config.camera_type == "aravis")
    throw std::invalid_argument("camera.type aravis: the GenICam camera is a 2D block (AravisCamera), not a depth "
                                "source; use it as its own block next to the plant");
  std::shared_ptr<ModbusGripper> gripper;
  if (config.gripper) gripper = std::make_shared<ModbusGripper>(*config.gripper);
  const std::string urdf = options.urdf_path.empty() ? motion::FindModelFile("ur10/ur10.urdf") : options.urdf_path;
  auto model = std::make_shared<motion::RobotModel>(motion::RobotModel::FromUrdfFile(urdf));
  auto chain = std::make_shared<motion::KinematicChain>(*model, options.root_link, "tcp");
  rc.limits.tool_position = [model, chain](const plants::ArmVector& q) -> Eigen::Vector3d {
    const Eigen::Isometry3d X_RT = chain->CalcPose(q);
    return X_RT.translation();
  };
  auto robot = std::make_shared<UrRobotDriver>(rc, secondary);
  robot->Connect();
  if (options.robot_cycles_itself) robot->RunInBackground();
  return HardwareDrivers{options, robot, gripper, camera};
}

std::unique_ptr<HardwarePlant> MakeHardwarePlant(const CellHardwareConfig& config) {
  return ConnectHardwareDrivers(config).MakePlant();
}

}  // namespace tracepick::hardware
