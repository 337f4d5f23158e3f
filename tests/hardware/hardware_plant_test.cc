#include "tracepick/plants/hardware/hardware_plant.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>

#include "tracepick/perception/image_io.h"
#include "tracepick/plants/hardware/cell_config_yaml.h"
#include "tracepick/plants/hardware/depth_replay.h"
#include "tracepick/plants/hardware/port_recorder.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/primitives/constant_value_source.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "ur_test_robot.h"

namespace tracepick::hardware {
namespace {

using plants::ArmVector;
using systems::testing::PortHarness;
namespace names = plants::port_names;
constexpr double kPeriod = 0.002;

class FakeGripper final : public GripperInterface {
 public:
  void Command(const plants::GripperCommand& c) override {
    c.Validate();
    last = c;
    ++commands;
  }
  plants::GripperState Poll() override {
    if (fail) throw std::runtime_error("Modbus gripper: reading status failed: Connection timed out");
    plants::GripperState s;
    s.jaw_width_m = 0.02;
    s.sealed = true;
    return s;
  }
  plants::GripperCommand last;
  int commands = 0;
  bool fail = false;
};

class FakeDepth final : public DepthCameraInterface {
 public:
  DepthCapture Capture() override {
    DepthCapture c;
    c.depth = perception::DepthImage(4, 3, 0.5f);
    c.intrinsics = perception::CameraIntrinsics(4, 3, 3.0, 3.0, 1.5, 1.0);
    ++captures;
    return c;
  }
  int captures = 0;
};

class HardwarePlantTest : public ::testing::Test {
 protected:
  void SetUp() override {
    measured_ << 0.1, -1.2, 1.4, -1.8, -1.57, 0.3;
    driver_ = robot_.ConnectDriver(robot_.Config(), measured_);
    gripper_ = std::make_shared<FakeGripper>();
    camera_ = std::make_shared<FakeDepth>();
    HardwarePlantOptions options;
    options.control_period = kPeriod;
    options.camera_period = 0.004;
    plant_ = std::make_unique<HardwarePlant>(options, driver_, gripper_, camera_);
    h_ = std::make_unique<PortHarness>(*plant_);
    h_->Fix(names::kJointPositionCommand, Eigen::VectorXd(measured_));
    h_->Fix(names::kGripperCommand, plants::GripperCommand{});
  }
  systems::EventStatus Step(bool send_state = true) {
    if (send_state) robot_.SendState(measured_);
    *robot_.time += kPeriod;
    t_ += kPeriod;
    h_->SetTime(t_);
    return h_->UnrestrictedUpdate();
  }
  const HardwareFault& Fault() { return h_->Eval<HardwareFault>("fault"); }

  testing::UrTestRobot robot_;
  ArmVector measured_;
  std::shared_ptr<UrRobotDriver> driver_;
  std::shared_ptr<FakeGripper> gripper_;
  std::shared_ptr<FakeDepth> camera_;
  std::unique_ptr<HardwarePlant> plant_;
  std::unique_ptr<PortHarness> h_;
  double t_ = 0;
};

TEST_F(HardwarePlantTest, HasThePlantPortContractPlusFault) {
  for (const char* in : {names::kJointPositionCommand, names::kJointVelocityCommand, names::kGripperCommand})
    EXPECT_NO_THROW(plant_->GetInputPort(in)) << in;
  for (const char* out : {names::kJointPosition, names::kJointVelocity, names::kGripperState, names::kXRTcp, names::kXRTcpS,
                          names::kXRTcpC, names::kCameraFrame, "fault"})
    EXPECT_NO_THROW(plant_->GetOutputPort(out)) << out;
  EXPECT_THROW(plant_->GetOutputPort(names::kCheatPartPoses), std::exception);  // sim only
}

TEST_F(HardwarePlantTest, StartsWhereTheArmIsAndReadRobotStateRefreshesIt) {
  // Before any update (what a planner reads at t0): the measured joints, not zeros.
  EXPECT_TRUE(systems::testing::OutputNear(*h_, names::kJointPosition, measured_));
  ArmVector moved = measured_;
  moved[0] += 0.1;
  robot_.SendState(moved);
  *robot_.time += kPeriod;
  driver_->Cycle();
  EXPECT_TRUE(systems::testing::OutputNear(*h_, names::kJointPosition, measured_));  // the context's copy
  plant_->ReadRobotState(&h_->context());
  EXPECT_TRUE(systems::testing::OutputNear(*h_, names::kJointPosition, moved));
}

TEST_F(HardwarePlantTest, StreamsCommandsAndReportsWhatWasMeasured) {
  ArmVector q = measured_;
  q[5] += 1e-5;
  h_->Fix(names::kJointPositionCommand, Eigen::VectorXd(q));
  plants::GripperCommand g;
  g.activate_module = true;
  h_->Fix(names::kGripperCommand, g);
  ASSERT_TRUE(Step().succeeded());
  ASSERT_TRUE(Step().succeeded());
  EXPECT_FALSE(Fault().active) << Fault().message;
  EXPECT_TRUE(systems::testing::OutputNear(*h_, names::kJointPosition, measured_));
  const auto inputs = robot_.rtde.WaitForInputs(3);
  ASSERT_EQ(inputs.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<double>(inputs.back()[5]), q[5]);
  EXPECT_TRUE(gripper_->last.activate_module);
  EXPECT_TRUE(h_->Eval<plants::GripperState>(names::kGripperState).sealed);
  // X_R_* from FK of the measured joints with the URDF tool offsets.
  const auto model = motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"));
  for (const char* frame : {"tcp", "tcp_s", "tcp_c"}) {
    const Eigen::Isometry3d expected = motion::KinematicChain(model, "base_link", frame).CalcPose(measured_);
    const std::string port = std::string("X_R_") + frame;
    EXPECT_TRUE(h_->Eval<Eigen::Isometry3d>(port).isApprox(expected, 1e-12)) << port;
  }
  // Camera: captured at the first update and every camera_period (0.004 s = 2 updates) after.
  EXPECT_EQ(camera_->captures, 1);
  Step();
  EXPECT_EQ(camera_->captures, 2);
  const auto& frame = h_->Eval<plants::CameraFrame>(names::kCameraFrame);
  EXPECT_EQ(frame.depth.width(), 4);
  EXPECT_DOUBLE_EQ(frame.timestamp, t_);
  EXPECT_TRUE(frame.X_RC.isApprox(h_->Eval<Eigen::Isometry3d>(names::kXRTcpC), 1e-12));  // no recorded pose: FK
}

TEST_F(HardwarePlantTest, InvalidGripperGoalLatchesAFaultAndStopsTheArm) {
  Step();
  plants::GripperCommand g;
  g.speed_mm_s = 200;
  h_->Fix(names::kGripperCommand, g);
  ASSERT_TRUE(Step().succeeded());  // the fault is on the port, the diagram keeps running
  const HardwareFault fault = Fault();
  ASSERT_TRUE(fault.active);
  EXPECT_EQ(fault.source, "gripper");
  EXPECT_NE(fault.message.find("speed"), std::string::npos) << fault.message;
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));
  const std::size_t sent = robot_.rtde.WaitForStopRequest().size();
  ASSERT_GT(sent, 0u) << "no stop request reached the controller";
  EXPECT_EQ(robot_.rtde.inputs().size(), sent);  // nothing after the stop
  h_->Fix(names::kGripperCommand, plants::GripperCommand{});
  Step();
  Step();
  EXPECT_TRUE(Fault().active);  // latched
  EXPECT_EQ(robot_.rtde.inputs().size(), sent);
  plant_->ResetFault(&h_->context());
  EXPECT_FALSE(Fault().active);
  Step();
  EXPECT_EQ(robot_.rtde.WaitForInputs(sent + 1).size(), sent + 1);
  EXPECT_GT(std::get<std::int32_t>(robot_.rtde.inputs().back()[6]), 0);
}

TEST_F(HardwarePlantTest, GripperTimeoutAndStateLossAreFaults) {
  Step();
  gripper_->fail = true;
  Step();
  EXPECT_EQ(Fault().source, "gripper");
  EXPECT_NE(Fault().message.find("timed out"), std::string::npos);
}

TEST_F(HardwarePlantTest, LostRobotStateLatchesAWatchdogFaultOnThePort) {
  Step();
  for (int k = 0; k < 3; ++k) Step(/*send_state=*/false);
  EXPECT_TRUE(Fault().active);
  EXPECT_EQ(Fault().source, "watchdog");
  EXPECT_NE(Fault().message.find("no RTDE state package for 3 cycles"), std::string::npos) << Fault().message;
}

constexpr const char* kCellYaml = R"(
control_period: 0.002
camera_period: 0.5
robot:
  host: 127.0.0.1
  rtde_port: 30004
  secondary_port: 30002
  joint_limits: ur10_default
  command_timeout: 0.05
  stop_deceleration: 3.0
  workspace: {min: [-1.3, -1.3, -0.1], max: [1.3, 1.3, 1.6]}
gripper:
  host: 127.0.0.1
  port: 1502
  timeout: 0.1
  goal: {inside_grip: 10, outside_grip: 11, speed_mm_s: 12, force_n: 13, distance_mm: 14, activate_module: 15, module_strength: 16, pad: 17, goal_sequence: 18}
  status:
    registers: holding
    jaw_width: {address: 30, scale: 1.0e-4}
    vacuum_level: {address: 32, scale: 0.001}
  sealed_on: 0.7
  sealed_off: 0.5
camera:
  type: replay
  replay: rec/frames.yaml
)";

TEST(CellConfigTest, ParsesEverySection) {
  const CellHardwareConfig c = ParseCellConfig(kCellYaml, "cell.yaml", "/data/cell");
  EXPECT_EQ(c.robot.host, "127.0.0.1");
  EXPECT_EQ(c.secondary_port, 30002);
  EXPECT_DOUBLE_EQ(c.robot.script.stop_deceleration, 3.0);
  EXPECT_DOUBLE_EQ(c.robot.limits.workspace_max.z(), 1.6);
  EXPECT_EQ(c.joint_limits, "ur10_default");
  ASSERT_TRUE(c.gripper.has_value());
  EXPECT_EQ(c.gripper->port, 1502);
  EXPECT_EQ(c.gripper->map.pad, 17);
  EXPECT_FALSE(c.gripper->map.status_in_input_registers);
  EXPECT_DOUBLE_EQ(c.gripper->map.sealed_on, 0.7);
  EXPECT_EQ(c.gripper->map.jaw_width.address, 30);
  EXPECT_EQ(c.camera_type, "replay");
  EXPECT_EQ(c.camera_replay, "/data/cell/rec/frames.yaml");
}

TEST(CellConfigTest, TheDocumentedExampleParses) {
  const CellHardwareConfig c = LoadCellConfig(std::string(TRACEPICK_HW_SOURCE_DIR) + "/cell.example.yaml");
  EXPECT_EQ(c.robot.host, "192.168.1.10");
  EXPECT_FALSE(c.plant.robot_cycles_itself);  // what tracepick run needs
  EXPECT_EQ(c.joint_limits, "thesis_table_4_1");
  ASSERT_TRUE(c.gripper.has_value());
  EXPECT_EQ(c.gripper->map.goal_sequence, 8);
  EXPECT_EQ(c.robot.script.double_register_base, 24);
  EXPECT_EQ(c.robot.script.sequence_register, 24);
  EXPECT_EQ(c.camera_replay, std::string(TRACEPICK_HW_SOURCE_DIR) + "/recordings/bin1/frames.yaml");
  EXPECT_EQ(c.tracepen.source, "udp");
  EXPECT_EQ(c.tracepen.port, 5005);
  EXPECT_EQ(c.tracepen.calibration, std::string(TRACEPICK_HW_SOURCE_DIR) + "/pen_calibration.json");
  EXPECT_FALSE(c.home_q.has_value());  // commented out: its joints depend on the cell
  EXPECT_DOUBLE_EQ(c.movej_speed, 0.25);
  EXPECT_TRUE(c.has_geometry);  // the section spells out the simulated cell's layout
  EXPECT_EQ(c.geometry.bin.X_RB.matrix(), bullet::CellConfig{}.bin.X_RB.matrix());
  EXPECT_EQ(c.geometry.table.size, bullet::CellConfig{}.table.size);
}

TEST(CellConfigTest, MistakesNameTheKey) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, comand_timeout: 1}", "cell.yaml"), std::invalid_argument,
                                  "cell.yaml: robot.comand_timeout: unknown key");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {rtde_port: 30004}", "cell.yaml"), std::invalid_argument,
                                  "robot.host: missing");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: ''}", "cell.yaml"), std::invalid_argument,
                                  "robot.host: is empty");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("control_period: 0.002", "cell.yaml"), std::invalid_argument,
                                  "cell.yaml: robot: missing");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, joint_limits: fast}", "cell.yaml"), std::invalid_argument,
                                  "robot.joint_limits: unknown set 'fast'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ngripper: {goal: {force_n: 2}}", "cell.yaml"),
                                  std::invalid_argument, "cell.yaml: gripper: gripper register map: goal fields 'speed_mm_s' and 'force_n' share address 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, workspace: {min: [0, 0]}}", "cell.yaml"),
                                  std::invalid_argument, "robot.workspace.min: expected 3 numbers, got 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, command_timeout: x}", "cell.yaml"),
                                  std::invalid_argument, "robot.command_timeout: cannot read 'x'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, lookahead_time: 0.5}", "cell.yaml"),
                                  std::invalid_argument, "cell.yaml: robot: URScript servo options: lookahead_time = 0.5");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ncamera: {type: realsense}", "cell.yaml"),
                                  std::invalid_argument, "camera.type: 'realsense' is not none, replay or aravis");
}

std::unique_ptr<HardwarePlant> MakeOnLoopback(testing::UrTestRobot& robot, const std::string& yaml,
                                              const ArmVector& home) {
  CellHardwareConfig c = ParseCellConfig(yaml, "cell.yaml");
  c.robot.rtde_port = robot.rtde.port();
  c.secondary_port = robot.secondary.port();
  auto making = std::async(std::launch::async, [&] { return MakeHardwarePlant(c); });
  for (int i = 0; i < 1000 && !robot.rtde.started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (robot.rtde.started()) robot.SendState(home);
  return making.get();
}

TEST(CellConfigTest, TheWorkspaceBoxIsCheckedOnTheJawTcp) {
  testing::UrTestRobot robot;
  ArmVector home;
  home << 0, -1.57, 1.57, -1.57, -1.57, 0;
  auto plant = MakeOnLoopback(robot, "robot: {host: 127.0.0.1, joint_limits: ur10_default, workspace: {min: [-2, -2, -2], max: [2, 2, -1.9]}}", home);
  PortHarness h(*plant);
  h.Fix(names::kJointPositionCommand, Eigen::VectorXd(home));
  h.Fix(names::kGripperCommand, plants::GripperCommand{});
  robot.SendState(home);
  h.UnrestrictedUpdate();
  const HardwareFault& fault = h.Eval<HardwareFault>("fault");
  EXPECT_EQ(fault.source, "limits");
  EXPECT_NE(fault.message.find("tool position z ="), std::string::npos) << fault.message;
}

TEST(CellConfigTest, MakeHardwarePlantConnectsToTheCellInTheConfig) {
  testing::UrTestRobot robot;
  CellHardwareConfig c = ParseCellConfig("robot: {host: 127.0.0.1, joint_limits: ur10_default}", "cell.yaml");
  c.robot.rtde_port = robot.rtde.port();
  c.secondary_port = robot.secondary.port();
  auto making = std::async(std::launch::async, [&] { return MakeHardwarePlant(c); });
  for (int i = 0; i < 1000 && !robot.rtde.started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(robot.rtde.started());
  ArmVector home;
  home << 0, -1.57, 1.57, -1.57, -1.57, 0;
  robot.SendState(home);
  std::unique_ptr<HardwarePlant> plant = making.get();
  EXPECT_TRUE(robot.secondary.WaitFor("def tracepick_servo():"));
  PortHarness h(*plant);
  h.Fix(names::kJointPositionCommand, Eigen::VectorXd(home));
  h.Fix(names::kGripperCommand, plants::GripperCommand{});
  robot.SendState(home);
  ASSERT_TRUE(h.UnrestrictedUpdate().succeeded());
  EXPECT_FALSE(h.Eval<HardwareFault>("fault").active) << h.Eval<HardwareFault>("fault").message;
  EXPECT_TRUE(systems::testing::OutputNear(h, names::kJointPosition, home));
}

// q(t) = q0 + rate * t on joint 0: a stand-in for the pick diagram's joint reference.
class Ramp final : public systems::LeafSystem {
 public:
  Ramp(const ArmVector& q0, double rate) : q0_(q0), rate_(rate) {
    DeclareVectorOutputPort("q", 6, [this](const systems::Context& c, Eigen::VectorXd* y) {
      *y = q0_;
      (*y)[0] += rate_ * c.get_time();
    }, {time_ticket()});
  }

 private:
  ArmVector q0_;
  double rate_;
};

TEST(HardwarePlantDiagramTest, ADiagramStreamsThroughThePlantAndStopsOnAnInjectedFault) {
  testing::UrTestRobot robot;
  ArmVector home;
  home << 0.2, -1.57, 1.57, -1.57, -1.57, 0;
  std::shared_ptr<UrRobotDriver> driver = robot.ConnectDriver(robot.Config(), home);
  const std::string log = (std::filesystem::temp_directory_path() / ("tracepick_hw_diagram_" + std::to_string(getpid()) + ".jsonl")).string();
  systems::DiagramBuilder builder("cell");
  HardwarePlantOptions options;
  options.control_period = kPeriod;
  auto* plant = builder.AddNamedSystem<HardwarePlant>("plant", options, driver);
  auto* ramp = builder.AddNamedSystem<Ramp>("reference", home, 0.05);
  auto* gripper = builder.AddNamedSystem<systems::ConstantValueSource<plants::GripperCommand>>("gripper_goal", plants::GripperCommand{});
  auto* recorder = builder.AddNamedSystem<PortRecorder>("recorder", log, kPeriod);
  builder.Connect(ramp->GetOutputPort("q"), plant->GetInputPort(names::kJointPositionCommand));
  builder.Connect(gripper->GetOutputPort("y"), plant->GetInputPort(names::kGripperCommand));
  for (const char* port : {names::kJointPosition, names::kJointVelocity, names::kXRTcp, names::kGripperState, "fault"})
    builder.Connect(plant->GetOutputPort(port), recorder->GetInputPort(port));
  builder.ExportOutput(plant->GetOutputPort("fault"), "fault");
  auto diagram = builder.Build();
  systems::Simulator simulator(*diagram);
  simulator.Initialize();
  // Lock-step: the fake controller sends one state package per control period.
  int k = 0;
  auto advance = [&](bool send_state) {
    ++k;
    if (send_state) robot.SendState(home);
    *robot.time = k * kPeriod;
    simulator.AdvanceTo(k * kPeriod);
  };
  for (int i = 0; i < 20; ++i) advance(true);
  const auto& fault = [&]() -> const HardwareFault& { return diagram->GetOutputPort("fault").Eval<HardwareFault>(simulator.get_context()); };
  EXPECT_FALSE(fault().active) << fault().message;
  robot.rtde.WaitForInputs(16);
  const auto streamed = robot.rtde.inputs();
  ASSERT_GE(streamed.size(), 15u);
  // The targets follow the reference (0.05 rad/s on joint 0) with an advancing sequence.
  const auto& last = streamed.back();
  EXPECT_GT(std::get<double>(last[0]), home[0]);
  EXPECT_LE(std::get<double>(last[0]), home[0] + 0.05 * 20 * kPeriod + 1e-12);
  EXPECT_EQ(std::get<std::int32_t>(last[6]), std::get<std::int32_t>(streamed[streamed.size() - 2][6]) + 1);
  // Injected fault: the controller goes silent.
  for (int i = 0; i < 5 && !fault().active; ++i) advance(false);
  ASSERT_TRUE(fault().active);
  EXPECT_EQ(fault().source, "watchdog");
  EXPECT_FALSE(robot.rtde.WaitForStopRequest().empty());
  EXPECT_TRUE(robot.secondary.WaitFor("def tracepick_stop()"));
  for (int i = 0; i < 3; ++i) advance(true);
  EXPECT_TRUE(fault().active);  // latched
  recorder->Flush();
  std::ifstream in(log);
  std::string line, last_line;
  int lines = 0;
  while (std::getline(in, line)) {
    last_line = line;
    ++lines;
  }
  std::filesystem::remove(log);
  EXPECT_GE(lines, 20);
  EXPECT_NE(last_line.find("\"active\":true"), std::string::npos) << last_line;
}

}  // namespace
}  // namespace tracepick::hardware
