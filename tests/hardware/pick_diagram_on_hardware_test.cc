// The pick diagram of `tracepick run --plant hardware` (apps::HardwarePickRun) on the loopback
// peers: a simulated UR controller behind RTDE + the secondary interface (whose arm goes where
// it is told), a libmodbus gripper whose vacuum seals when switched on over the part, a depth replay of a
// recorded flat surface, and a replayed TracePen touch. Lock-step (the test's clock, one state
// package per control period): every assert is on the peers' counts and states, none on timing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <thread>

#include "modbus_test_server.h"
#include "tracepick/apps/tracepick/run_command.h"
#include "tracepick/perception/image_io.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/hardware/depth_replay.h"
#include "tracepick/plants/hardware/modbus_gripper.h"
#include "tracepick/plants/hardware/port_log.h"
#include "tracepick/plants/hardware/recorded_cell.h"
#include "tracepick/plants/hardware/robot_limits.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "ur_test_robot.h"

#include <nlohmann/json.hpp>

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
    pad_ = std::make_shared<motion::KinematicChain>(*model_, "base_link", "tcp_s");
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
  // where the last target put it (one state package), the vacuum seals while it is switched on and
  // the pad is on the part.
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
      // A pad seals on the part only: within 2 mm of the touched face (z 0.06), or once holding.
      sealed_ = vacuum && (sealed_ || pad_->CalcPose(q_).translation().z() < 0.06 + 0.002);
      modbus_.SetInput(102, sealed_ ? 900 : 0);
      robot_.SendState(q_);
      *robot_.time = t + kPeriod;
      ++steps_;
    };
    return o;
  }
  // cell.yaml of a real-time run on the peers with robot.home = home_ (+ `robot_extra` keys inside
  // robot:, + `tail` sections); returns its path.
  std::string WriteCellWithHome(const std::string& robot_extra, const std::string& tail) const {
    const std::string cell = (dir_ / "cell.yaml").string();
    std::ostringstream home;
    for (int i = 0; i < 6; ++i) home << (i ? ", " : "") << std::setprecision(17) << home_[i];
    std::ofstream(cell) << "control_period: 0.002\ncamera_period: 0.05\n"
                        << "robot: {host: 127.0.0.1, rtde_port: " << robot_.rtde.port()
                        << ", secondary_port: " << robot_.secondary.port()
                        << ", joint_limits: ur10_default, background_cycle: false, missed_state_cycles: 50, command_timeout: 0.5"
                        << ", home: [" << home.str() << "]" << robot_extra << "}\n"
                        << "gripper: {host: 127.0.0.1, port: " << modbus_.port() << ", timeout: 1.0}\n"
                        << "camera: {type: replay, replay: frames.yaml}\n"
                        << "tracepen: {source: replay, replay: pen.csv, calibration: pen.json}\n"
                        << tail;
    return cell;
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
  std::shared_ptr<motion::KinematicChain> pad_;
  bool sealed_ = false;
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
    // Cycles run one after another here (no touch-ahead): a cycle's time runs to its release.
    double phases = 0.0;
    for (const auto& [name, seconds] : r.phases) phases += seconds;
    EXPECT_EQ(r.phases.front().first, "wait_touch");
    EXPECT_EQ(r.phases.back().first, "release");
    EXPECT_NEAR(r.cycle_time_s, phases, 1e-6);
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
  // The arm starts away from home (where the operator left it): the run moves it there with a
  // movej first, which the controller executes at the registers' speed.
  const std::string cell = WriteCellWithHome(", movej_speed: 0.5", "");
  ArmVector start = home_;
  start[0] += 0.4;
  start[3] -= 0.2;
  testing::UrTestController controller(&robot_, start);  // the run's driver uses the real clock
  controller.Run();
  std::atomic<bool> stop{false};
  std::thread gripper([&] {
    while (!stop) {
      modbus_.SetInput(102, modbus_.holding(5) == 1 ? 900 : 0);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  auto join = [&] {
    stop = true;
    gripper.join();
    controller.Stop();
  };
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
    join();
    throw;
  }
  join();
  EXPECT_EQ(status, 0) << err.str();
  EXPECT_NE(out.str().find("moving to robot.home with movej at 50 % of the ur10_default limits"), std::string::npos)
      << out.str();
  const auto movejs = controller.movejs();
  ASSERT_EQ(movejs.size(), 1u);
  EXPECT_LT((movejs[0].start - start).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((movejs[0].target - home_).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(movejs[0].v, 0.5 * Limits().v_max.minCoeff());
  EXPECT_DOUBLE_EQ(movejs[0].a, 0.5 * Limits().a_max.minCoeff());
  EXPECT_GE(movejs[0].end_step, 0);  // it arrived before the diagram streamed (else "during a movej")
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

// Recording a run on the peers and replaying it through the same pick diagram on the log
// (RecordedCell): the diagram's commands match the recorded ones step for step; a changed
// config value (the sequencer's move speed) shows where they part.
TEST_F(PickOnHardwareTest, AReplayOfTheRecordedRunMatchesAndAChangedSpeedDiverges) {
  apps::HardwareRunResult recorded;
  {
    apps::HardwarePickRun run = MakeRun(Limits(), 1);
    recorded = run.Run();
  }
  ASSERT_FALSE(recorded.fault.active) << recorded.fault.message;
  ASSERT_EQ(recorded.records.size(), 1u);
  ASSERT_TRUE(recorded.records[0].success) << recorded.records[0].message;
  const std::vector<PortLogLine> log = LoadPortLog((dir_ / "ports.jsonl").string());
  ASSERT_TRUE(log.front().q_command.has_value());  // format 2: the commands are in the log
  ASSERT_TRUE(log.front().gripper_command.has_value());
  auto replay = [&](const diagrams::PickSimulationConfig& pick, apps::HardwareRunResult* result) {
    auto cell = std::make_shared<RecordedCell>(log, kPeriod);
    HardwareDrivers d;
    d.options.control_period = kPeriod;
    d.options.camera_period = 0.05;
    d.robot = cell;
    d.gripper = cell;
    d.camera = std::make_shared<DepthReplaySource>((dir_ / "frames.yaml").string());
    apps::HardwareRunOptions o;
    o.cycles = 1;
    o.duration = cell->end_time();
    o.before_step = [cell](double t) { cell->BeginStep(t); };
    apps::HardwarePickRun run(pick, "ur10_default", std::move(d), pen_, o);
    *result = run.Run();
    return cell->divergence();
  };
  diagrams::PickSimulationConfig pick;
  pick.policy = diagrams::ProposerPolicy::kPen;  // as recorded (MakeRun)
  const std::size_t inputs_before = robot_.rtde.input_count();
  apps::HardwareRunResult same;
  const ReplayDivergence d = replay(pick, &same);
  EXPECT_FALSE(d.diverged()) << d.ToJson();
  EXPECT_EQ(d.compared, recorded.steps);  // every step compared
  EXPECT_EQ(same.steps, recorded.steps);
  ASSERT_EQ(same.records.size(), 1u);
  EXPECT_TRUE(same.records[0].success);
  EXPECT_EQ(same.records[0].gripper, recorded.records[0].gripper);
  EXPECT_EQ(same.records[0].phases, recorded.records[0].phases);
  EXPECT_EQ(robot_.rtde.input_count(), inputs_before);  // the replay moved nothing
  // A slower move to the ready pose: the commands part at the start of that move.
  diagrams::PickSimulationConfig slower = pick;
  slower.sequencer.move_speed = 0.5;
  apps::HardwareRunResult changed;
  const ReplayDivergence e = replay(slower, &changed);
  ASSERT_TRUE(e.joint_diverged) << e.ToJson();
  EXPECT_GT(e.joint_time, 0.0);
  EXPECT_LT(e.joint_time, recorded.end_time);
  EXPECT_GE(e.joint, 0);
  EXPECT_LT(e.joint, 6);
  EXPECT_GT(e.joint_magnitude, 1e-9);
  EXPECT_NEAR(std::abs(e.joint_replayed - e.joint_recorded), e.joint_magnitude, 1e-12);
  EXPECT_GE(e.max_joint_magnitude, e.joint_magnitude);
  const nlohmann::json j = nlohmann::json::parse(e.ToJson());
  EXPECT_TRUE(j["diverged"].get<bool>());
  EXPECT_EQ(j["joint"]["joint"].get<int>(), e.joint);
  EXPECT_DOUBLE_EQ(j["joint"]["time"].get<double>(), e.joint_time);
}

// The same through `tracepick run --plant replay` (the cell.yaml of the run, the log, a
// report): exit 0 and no divergence for the same config, 3 and the first divergence for a
// changed speed.
TEST_F(PickOnHardwareTest, TheRunCommandReplaysARecordedRunAndReportsDivergence) {
  {
    apps::HardwarePickRun run = MakeRun(Limits(), 1);
    ASSERT_FALSE(run.Run().fault.active);
  }
  const std::string cell = (dir_ / "cell.yaml").string();
  const std::string base = "control_period: 0.002\ncamera_period: 0.05\n"
                           "robot: {host: 192.0.2.1, joint_limits: ur10_default}\n"
                           "camera: {type: replay, replay: frames.yaml}\n"
                           "tracepen: {source: replay, replay: pen.csv, calibration: pen.json}\n";
  std::ofstream(cell) << base;
  apps::RunOptions options;
  options.plant = "replay";
  options.config = cell;
  options.policy = "pen";
  options.record_in = (dir_ / "ports.jsonl").string();
  options.out = (dir_ / "replay").string();
  std::ostringstream out, err;
  EXPECT_EQ(apps::RunRun(options, out, err), 0) << out.str() << err.str();
  EXPECT_NE(out.str().find("cycle 1: picked"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("replay: the commands match the recording"), std::string::npos) << out.str();
  {
    std::ifstream in(dir_ / "replay" / "divergence.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_FALSE(j["diverged"].get<bool>());
    EXPECT_TRUE(j["joint"].is_null());
    EXPECT_GT(j["compared_steps"].get<int>(), 1000);
  }
  std::ofstream(dir_ / "slow.yaml") << "motion: {move_speed: 0.5}\n";
  std::ofstream(cell) << base << "pick_config: slow.yaml\n";
  options.divergence = (dir_ / "slow.json").string();
  std::ostringstream out2, err2;
  EXPECT_EQ(apps::RunRun(options, out2, err2), 3) << out2.str() << err2.str();
  EXPECT_NE(out2.str().find("replay: joint commands diverged at t = "), std::string::npos) << out2.str();
  std::ifstream in(dir_ / "slow.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["diverged"].get<bool>());
  EXPECT_GT(j["joint"]["magnitude_rad"].get<double>(), 1e-9);
  // The pen must be a recording to replay.
  std::ofstream(cell) << "robot: {host: 192.0.2.1}\ntracepen: {source: udp, port: 5005, calibration: pen.json}\n";
  TRACEPICK_EXPECT_THROWS_MESSAGE(apps::RunRun(options, out2, err2), std::invalid_argument,
                                  "tracepen.source is udp: a replay needs the run's pen recording");
}

TEST_F(PickOnHardwareTest, ThePlannerTakesTheCellGeometryOfTheRun) {
  // A bin to the robot's left: the ready pose (the camera above the bin's rim centre) follows it.
  apps::HardwareRunOptions o = LockStep(1);
  o.cell_geometry.bin.X_RB = Eigen::Translation3d(0.2, 0.7, 0.01);
  apps::HardwarePickRun run(diagrams::PickSimulationConfig{}, "ur10_default", Connect(Limits()), pen_, o);
  const motion::KinematicChain camera(*model_, "base_link", "tcp_c");
  const Eigen::Vector3d p = camera.CalcPose(run.setup().sequencer.ready_q).translation();
  EXPECT_NEAR(p.x(), 0.2, 1e-3);
  EXPECT_NEAR(p.y(), 0.7, 1e-3);
}

TEST_F(PickOnHardwareTest, TheRunCommandRefusesAMovejToHomeThroughTheBin) {
  // A thick-walled bin around the tool at home: the straight joint move there would sweep the
  // arm through it. Nothing moves; the error says why.
  const Eigen::Vector3d p = tcp_->CalcPose(home_).translation();
  std::ostringstream bin;
  bin << "cell: {bin: {inner_size: [0.02, 0.02, 2.0], wall_thickness: 0.4, position: [" << p.x() + 0.15 << ", "
      << p.y() << ", -0.5]}}\n";
  const std::string cell = WriteCellWithHome("", bin.str());
  ArmVector start = home_;
  start[0] += 0.4;
  testing::UrTestController controller(&robot_, start);
  controller.Run();
  apps::RunOptions options;
  options.plant = "hardware";
  options.config = cell;
  options.policy = "pen";
  options.duration = 1.0;
  std::ostringstream out, err;
  std::string message;
  try {
    apps::RunRun(options, out, err);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  controller.Stop();
  EXPECT_NE(message.find("robot.home: the movej from the arm's joints to home would hit the cell"), std::string::npos)
      << message;
  EXPECT_TRUE(controller.movejs().empty());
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
