// The pick diagram of `tracepick run --plant hardware` (apps::HardwarePickRun) on the loopback
// peers: a simulated UR controller behind RTDE + the secondary interface (whose arm goes where
// it is told), a libmodbus gripper whose vacuum seals when switched on, a depth replay of a
// recorded flat surface, and a replayed TracePen touch. Lock-step (the test's clock, one state
// package per control period): every assert is on the peers' counts and states, none on timing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "modbus_test_server.h"
#include "tracepick/apps/tracepick/run_command.h"
#include "tracepick/perception/image_io.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/hardware/depth_replay.h"
#include "tracepick/plants/hardware/modbus_gripper.h"
#include "tracepick/plants/hardware/robot_limits.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "ur_test_robot.h"

namespace tracepick::hardware {
namespace {

namespace fs = std::filesystem;
using plants::ArmVector;
constexpr double kPeriod = 0.002;

plants::ArmVector Targets(const std::vector<RtdeValue>& input) {
  ArmVector q;
  for (int i = 0; i < 6; ++i) q[i] = std::get<double>(input[static_cast<std::size_t>(i)]);
  return q;
}

class PickOnHardwareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tracepick_pick_hw_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    home_ = bullet::CellConfig{}.initial_q;
    // A recorded frame of a flat surface 0.45 m in front of the camera (the view height), no
    // pose: the plant takes the camera pose from FK, so the surface lies under the touched point.
    perception::WriteDepthPng(perception::DepthImage(320, 240, 0.45f), (dir_ / "flat.png").string());
    std::ofstream(dir_ / "frames.yaml") << "intrinsics: {width: 320, height: 240, fx: 307.5, fy: 307.5, cx: 159.5, cy: 119.5}\n"
                                           "frames:\n  - {depth: flat.png}\n";
    // The operator touches the middle of the bin, 5 cm above its floor (a part's top face), and
    // presses at 1 s and 12 s; the tracker streams at 50 Hz (X_RP = identity).
    {
      std::ofstream pen(dir_ / "pen.csv");
      pen << "t,x,y,z,qw,qx,qy,qz,button\n";
      for (int i = 0; i <= 1500; ++i) {
        const double t = 0.02 * i;
        const bool press = i == 50 || i == 600;
        pen << t << ",0.75,0.0,0.06,0,1,0,0," << (press ? 1 : 0) << "\n";
      }
    }
    std::ofstream(dir_ / "pen.json") << R"({"X_RP": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})";
    TracePenConfig pen;
    pen.source = "replay";
    pen.replay = (dir_ / "pen.csv").string();
    pen.calibration = (dir_ / "pen.json").string();
    pen_ = std::make_shared<const PenSourceFactory>(pen);
    model_ = std::make_shared<motion::RobotModel>(motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf")));
    tcp_ = std::make_shared<motion::KinematicChain>(*model_, "base_link", "tcp");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  RobotLimits Limits() const {
    RobotLimits limits = RobotLimits::FromJointLimits(motion::JointLimits::Named("ur10_default"));
    auto chain = tcp_;
    limits.tool_position = [chain](const ArmVector& q) -> Eigen::Vector3d { return chain->CalcPose(q).translation(); };
    return limits;
  }
  HardwareDrivers Connect(const RobotLimits& limits) {
    UrDriverConfig config = robot_.Config();
    config.limits = limits;
    HardwareDrivers d;
    d.robot = robot_.ConnectDriver(config, home_);
    ModbusGripperConfig g;
    g.port = modbus_.port();
    g.timeout = 1.0;
    d.gripper = std::make_shared<ModbusGripper>(g);
    d.camera = std::make_shared<DepthReplaySource>((dir_ / "frames.yaml").string());
    d.options.control_period = kPeriod;
    d.options.camera_period = 0.05;
    return d;
  }
  // The fake controller's side of one control period, before the plant's update: the arm is
  // where the last target put it (one state package), the vacuum seals while it is switched on.
  apps::HardwareRunOptions LockStep(int cycles) {
    apps::HardwareRunOptions o;
    o.cycles = cycles;
    o.record = (dir_ / "ports.jsonl").string();
    o.before_step = [this](double t) {
      if (dropped_) return;
      if (steps_ > 0) {
        const std::vector<RtdeValue> last = robot_.rtde.WaitForInputCount(1 + static_cast<std::size_t>(steps_), 1.0);
        if (!last.empty() && std::get<std::int32_t>(last[6]) > 0) q_ = Targets(last);
      } else {
        q_ = home_;
      }
      if (steps_ == drop_at_step_) {
        robot_.rtde.Drop();
        dropped_ = true;
        return;
      }
      const bool vacuum = modbus_.holding(5) == 1;
      vacuum_seen_ = vacuum_seen_ || vacuum;
      modbus_.SetInput(102, vacuum ? 900 : 0);
      robot_.SendState(q_);
      *robot_.time = t + kPeriod;
      ++steps_;
    };
    return o;
  }
  apps::HardwarePickRun MakeRun(const RobotLimits& limits, int cycles, const std::string& policy = "pen") {
    diagrams::PickSimulationConfig pick;
    pick.policy = diagrams::ParseProposerPolicy(policy);
    return apps::HardwarePickRun(pick, "ur10_default", Connect(limits), pen_, LockStep(cycles));
  }
  int RecordedLines() const {
    std::ifstream in(dir_ / "ports.jsonl");
    std::string line;
    int n = 0;
    while (std::getline(in, line)) ++n;
    return n;
  }

  fs::path dir_;
  testing::UrTestRobot robot_;
  testing::ModbusTestServer modbus_;
  std::shared_ptr<const PenSourceFactory> pen_;
  std::shared_ptr<motion::RobotModel> model_;
  std::shared_ptr<motion::KinematicChain> tcp_;
  ArmVector home_, q_;
  std::int64_t steps_ = 0;
  std::int64_t drop_at_step_ = -1;
  bool dropped_ = false;
  bool vacuum_seen_ = false;
};

TEST_F(PickOnHardwareTest, ConnectsStreamsAndPicksTwoCyclesFromReplayedTouches) {
  apps::HardwarePickRun run = MakeRun(Limits(), 2);
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_servo():"));  // connected: servo program sent
  const apps::HardwareRunResult result = run.Run();
  EXPECT_FALSE(result.fault.active) << result.fault.source << ": " << result.fault.message;
  ASSERT_EQ(result.records.size(), 2u);
  for (const auto& r : result.records) {
    EXPECT_TRUE(r.success) << r.cause << ": " << r.message;
    EXPECT_EQ(r.gripper.rfind("suction_", 0), 0u) << r.gripper;
    ASSERT_TRUE(r.pen_point_R.has_value());
    EXPECT_LT((*r.pen_point_R - Eigen::Vector3d(0.75, 0.0, 0.06)).norm(), 1e-6);
    // The streamed targets took the pad to the touched point (FK of the arm at the grip).
    ASSERT_TRUE(r.true_point_R.has_value());
    EXPECT_LT((*r.true_point_R - *r.pen_point_R).norm(), 0.01);
  }
  EXPECT_EQ(result.records[1].trial, 1);
  // Cycle 2 waited for the second press (12 s), not the first one again.
  EXPECT_GT(result.records[1].phases.front().second, 1.0);
  // Every control step sent one target (plus the registers at connect), and the run ended with
  // the stop on both paths.
  const auto stop = robot_.rtde.WaitForStopRequest();
  ASSERT_FALSE(stop.empty());
  EXPECT_EQ(static_cast<std::int64_t>(stop.size()), 1 + result.steps + 1);
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));
  EXPECT_TRUE(vacuum_seen_);  // the vacuum goal reached the Modbus gripper
  EXPECT_GE(RecordedLines(), result.steps);
}

TEST_F(PickOnHardwareTest, ATargetBeyondTheLimitsIsRefusedLatchedAndNeverSent) {
  // The client-side velocity limits at 30 % of what the planner uses: the first fast move
  // breaks them.
  RobotLimits limits = Limits();
  limits.v_max *= 0.3;
  apps::HardwarePickRun run = MakeRun(limits, 1);
  const apps::HardwareRunResult result = run.Run();
  ASSERT_TRUE(result.fault.active);
  EXPECT_EQ(result.fault.source, "limits");
  EXPECT_NE(result.fault.message.find("command refused"), std::string::npos) << result.fault.message;
  EXPECT_NE(result.fault.message.find("velocity"), std::string::npos) << result.fault.message;
  ASSERT_EQ(result.records.size(), 1u);
  EXPECT_EQ(result.records[0].cause, "hardware_fault");
  EXPECT_FALSE(result.records[0].success);
  // Nothing beyond the limits reached the controller: every streamed step is within v_max.
  const auto inputs = robot_.rtde.WaitForStopRequest();
  ASSERT_GE(inputs.size(), 3u);
  for (std::size_t i = 2; i + 1 < inputs.size(); ++i) {  // [0]: registers at connect; last: the stop
    const ArmVector v = (Targets(inputs[i]) - Targets(inputs[i - 1])) / kPeriod;
    for (int j = 0; j < 6; ++j) ASSERT_LE(std::abs(v[j]), limits.v_max[j] + 1e-9) << "input " << i << " joint " << j;
  }
  EXPECT_EQ(std::get<std::int32_t>(inputs.back()[6]), -1);
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));
  EXPECT_EQ(robot_.rtde.input_count(), inputs.size());  // and nothing after the stop
}

TEST_F(PickOnHardwareTest, StopsWithALatchedFaultWhenTheControllerDropsRtdeMidCycle) {
  drop_at_step_ = 150;  // 0.3 s in: on the way to the ready pose
  apps::HardwarePickRun run = MakeRun(Limits(), 3);
  const std::size_t writes_before = static_cast<std::size_t>(modbus_.writes());
  const apps::HardwareRunResult result = run.Run();
  ASSERT_TRUE(result.fault.active);
  EXPECT_EQ(result.fault.source, "robot");
  ASSERT_EQ(result.records.size(), 1u);  // the later cycles never started
  EXPECT_EQ(result.records[0].cause, "hardware_fault");
  EXPECT_EQ(result.records[0].phases.back().first, "wait_touch");
  // The run stopped in the step that saw the drop; the stop program went out over 30002.
  EXPECT_EQ(result.steps, drop_at_step_ + 1);
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));
  // The streamed targets moved the arm before the drop (streaming worked).
  const auto inputs = robot_.rtde.inputs();

  EXPECT_EQ(inputs.size(), static_cast<std::size_t>(1 + drop_at_step_));
  EXPECT_GT((Targets(inputs.back()) - home_).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_GE(static_cast<std::size_t>(modbus_.writes()), writes_before);
}

TEST_F(PickOnHardwareTest, AnInterruptStopsTheArmAtOnce) {
  std::atomic<bool> interrupt{false};
  apps::HardwareRunOptions options = LockStep(2);
  const auto step = options.before_step;
  options.before_step = [&](double t) {
    step(t);
    if (steps_ == 300) interrupt = true;  // 0.6 s in (Ctrl-C)
  };
  options.interrupt = &interrupt;
  apps::HardwarePickRun run(diagrams::PickSimulationConfig{}, "ur10_default", Connect(Limits()), pen_, options);
  const apps::HardwareRunResult result = run.Run();
  EXPECT_TRUE(result.interrupted);
  EXPECT_FALSE(result.fault.active);
  EXPECT_EQ(result.steps, 300);
  ASSERT_EQ(result.records.size(), 1u);
  EXPECT_EQ(result.records[0].cause, "interrupted");
  const auto inputs = robot_.rtde.WaitForStopRequest();
  ASSERT_FALSE(inputs.empty());
  EXPECT_EQ(inputs.size(), 1u + 300u + 1u);  // connect, one per step, the stop
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));
}

// `tracepick run --plant hardware --config cell.yaml` as the command runs it: cell.yaml, the
// real clock, the plant cycling the driver (paced by the state packages), against a controller
// thread that answers every 2 ms and seals the vacuum while it is on. The watchdog thresholds
// are generous so a loaded machine cannot trip them, and the run ends on --duration (4 s: past
// the touch at 1 s, the capture and the approach), so the asserts are on what the peers and the
// files saw, not on timing.
TEST_F(PickOnHardwareTest, TheRunCommandDrivesTheCellOfItsConfigInRealTime) {
  const std::string cell = (dir_ / "cell.yaml").string();
  std::ofstream(cell) << "control_period: 0.002\ncamera_period: 0.05\n"
                      << "robot: {host: 127.0.0.1, rtde_port: " << robot_.rtde.port()
                      << ", secondary_port: " << robot_.secondary.port()
                      << ", joint_limits: ur10_default, background_cycle: false, missed_state_cycles: 50, command_timeout: 0.5}\n"
                      << "gripper: {host: 127.0.0.1, port: " << modbus_.port() << ", timeout: 1.0}\n"
                      << "camera: {type: replay, replay: frames.yaml}\n"
                      << "tracepen: {source: replay, replay: pen.csv, calibration: pen.json}\n";
  std::atomic<bool> stop{false};
  std::thread controller([&] {
    while (!stop && !robot_.rtde.started()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ArmVector q = home_;
    while (!stop) {
      const std::size_t n = robot_.rtde.input_count();
      if (n > 1) {
        const std::vector<RtdeValue> last = robot_.rtde.WaitForInputCount(n, 0.0);
        if (!last.empty() && std::get<std::int32_t>(last[6]) > 0) q = Targets(last);
      }
      modbus_.SetInput(102, modbus_.holding(5) == 1 ? 900 : 0);
      try {
        robot_.SendState(q);
      } catch (const std::exception&) {
        return;  // the client is gone
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  apps::RunOptions options;
  options.plant = "hardware";
  options.config = cell;
  options.policy = "pen";
  options.duration = 4.0;
  options.out = (dir_ / "out").string();
  options.record = (dir_ / "ports.jsonl").string();
  std::ostringstream out, err;
  int status = -1;
  try {
    status = apps::RunRun(options, out, err);
  } catch (...) {
    stop = true;
    controller.join();
    throw;
  }
  stop = true;
  controller.join();
  EXPECT_EQ(status, 0) << err.str();
  EXPECT_NE(out.str().find("stopped: --duration 4 s passed"), std::string::npos) << out.str();
  std::ifstream trials(dir_ / "out" / "trials.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(trials, line));
  EXPECT_NE(line.find("\"cause\":\"timeout\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"gripper\":\"suction_L\""), std::string::npos) << line;  // proposed and planned
  EXPECT_NE(line.find("[\"approach\","), std::string::npos) << line;               // and moved down to it
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
  EXPECT_GE(RecordedLines(), 1000);  // 2000 control steps in 4 s, one log line each
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_servo():"));
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));  // the end of the run stops the arm
  EXPECT_FALSE(robot_.rtde.WaitForStopRequest().empty());
}

TEST_F(PickOnHardwareTest, TheRunCommandRefusesADriverOnItsOwnThread) {
  const std::string cell = (dir_ / "cell.yaml").string();
  std::ofstream(cell) << "robot: {host: 192.0.2.1, background_cycle: true}\n"
                      << "tracepen: {source: replay, replay: pen.csv, calibration: pen.json}\n";
  apps::RunOptions options;
  options.plant = "hardware";
  options.config = cell;
  std::ostringstream out, err;
  EXPECT_THROW(
      {
        try {
          apps::RunRun(options, out, err);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("robot.background_cycle: true"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace tracepick::hardware
