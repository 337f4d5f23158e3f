#include "tracepick/plants/hardware/ur_robot_driver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "ur_test_robot.h"

#include <thread>

namespace tracepick::hardware {
namespace {

using plants::ArmVector;
using testing::UrTestRobot;

constexpr double kPeriod = 0.002;

std::int32_t Sequence(const std::vector<RtdeValue>& input) { return std::get<std::int32_t>(input[6]); }
double Target(const std::vector<RtdeValue>& input, int i) { return std::get<double>(input[i]); }

class UrRobotDriverTest : public ::testing::Test {
 protected:
  // One control period: the robot sends state (unless `send_state` is false), time advances,
  // the diagram commands q (unless nullopt), the driver cycles.
  void Step(std::optional<ArmVector> q, bool send_state = true) {
    if (send_state) robot_.SendState(measured_);
    *robot_.time += kPeriod;
    if (q) driver_->Command(*q, ArmVector::Zero());
    driver_->Cycle();
  }
  void Connect(UrDriverConfig config) { driver_ = robot_.ConnectDriver(std::move(config)); }
  void Connect() { Connect(robot_.Config()); }

  UrTestRobot robot_;
  std::unique_ptr<UrRobotDriver> driver_;
  ArmVector measured_ = ArmVector::Zero();
};

TEST_F(UrRobotDriverTest, ConnectSetsUpRecipesAndSendsTheServoProgram) {
  Connect();
  EXPECT_EQ(robot_.rtde.requested_protocol(), 2);
  EXPECT_EQ(robot_.rtde.output_recipe().names,
            (std::vector<std::string>{"timestamp", "actual_q", "actual_qd", "actual_TCP_pose", "robot_mode", "safety_mode"}));
  EXPECT_DOUBLE_EQ(robot_.rtde.output_frequency(), 500.0);
  EXPECT_EQ(robot_.rtde.input_recipe().names,
            (std::vector<std::string>{"input_double_register_0", "input_double_register_1", "input_double_register_2",
                                      "input_double_register_3", "input_double_register_4", "input_double_register_5",
                                      "input_int_register_0", "input_int_register_1", "input_double_register_6",
                                      "input_double_register_7"}));
  EXPECT_EQ(robot_.rtde.input_recipe().names[5], "input_double_register_5");
  EXPECT_TRUE(robot_.rtde.started());
  ASSERT_TRUE(robot_.secondary.WaitFor("end\n"));
  const std::string script = robot_.secondary.text();
  EXPECT_NE(script.find("def tracepick_servo():"), std::string::npos);
  EXPECT_NE(script.find("read_input_float_register(5)"), std::string::npos);
  EXPECT_NE(script.find("read_input_float_register(5)], 0, 0, 0.002, 0.1, 300)"), std::string::npos);
  EXPECT_NE(script.find("stopj(2)"), std::string::npos);
  EXPECT_EQ(driver_->state().packages, 1u);
  EXPECT_FALSE(driver_->fault().active);
}

TEST_F(UrRobotDriverTest, StreamsTargetsWithAnAdvancingSequence) {
  Connect();
  measured_ << 0.1, -1.0, 1.2, -1.5, -1.57, 0.0;
  robot_.SendState(measured_);
  driver_->Cycle();  // picks up the measured pose; no command yet: nothing sent
  for (int k = 1; k <= 5; ++k) {
    ArmVector q = measured_;
    q[0] += 1e-5 * k;  // 0.005 rad/s, accelerating 2.5 rad/s^2 at the first step only
    Step(q);
  }
  const auto inputs = robot_.rtde.WaitForInputs(6);  // 1 initial (zeros, sequence 0) + 5
  ASSERT_EQ(inputs.size(), 6u);
  EXPECT_EQ(Sequence(inputs[0]), 0);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_EQ(Sequence(inputs[k]), k);
    EXPECT_DOUBLE_EQ(Target(inputs[k], 0), 0.1 + 1e-5 * k);
    EXPECT_DOUBLE_EQ(Target(inputs[k], 1), -1.0);
  }
  EXPECT_NEAR(driver_->state().q[2], 1.2, 1e-15);
  EXPECT_FALSE(driver_->fault().active);
}

TEST_F(UrRobotDriverTest, MissingStateStopsWithinOneControlPeriod) {
  Connect();
  for (int k = 0; k < 3; ++k) Step(measured_);
  ASSERT_FALSE(driver_->fault().active);
  const double state_time = *robot_.time;            // when the driver saw it
  int cycles = 0;
  while (!driver_->fault().active && cycles < 10) {
    Step(measured_, /*send_state=*/false);
    ++cycles;
  }
  const HardwareFault fault = driver_->fault();
  ASSERT_TRUE(fault.active);
  EXPECT_EQ(cycles, 3);
  EXPECT_EQ(fault.source, "watchdog");
  EXPECT_NE(fault.message.find("no RTDE state package for 3 cycles"), std::string::npos) << fault.message;
  // The fault condition holds from state_time + 3 periods; the stop left in that same cycle.
  EXPECT_EQ(driver_->stops_sent(), 1);
  EXPECT_LE(driver_->first_stop_time() - (state_time + 3 * kPeriod), kPeriod + 1e-12);
  EXPECT_GE(driver_->first_stop_time(), state_time + 3 * kPeriod - 1e-12);
  // Both stop paths: sequence -1 over RTDE and a stopj program over the secondary interface.
  // 1 initial + 3 good cycles + 2 cycles that still streamed (1 and 2 missed packages) + the stop.
  const auto inputs = robot_.rtde.WaitForInputs(7);
  ASSERT_EQ(inputs.size(), 7u);
  EXPECT_EQ(Sequence(inputs.back()), -1);
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop():\n  stopj(2)\nend\n"));
  // Latched: state coming back and new commands do not move the arm.
  Step(measured_);
  Step(measured_);
  EXPECT_TRUE(driver_->fault().active);
  EXPECT_EQ(robot_.rtde.inputs().size(), 7u);
}

TEST_F(UrRobotDriverTest, DiagramSilenceStopsWithinOneControlPeriodOfTheTimeout) {
  UrDriverConfig config = robot_.Config();
  config.command_timeout = 0.01;  // 5 periods
  Connect(config);
  Step(measured_);
  const double last_command = *robot_.time;
  int cycles = 0;
  while (!driver_->fault().active && cycles < 20) {
    Step(std::nullopt);  // state keeps coming, the diagram is silent
    ++cycles;
  }
  const HardwareFault fault = driver_->fault();
  ASSERT_TRUE(fault.active);
  EXPECT_EQ(fault.source, "watchdog");
  EXPECT_NE(fault.message.find("no new command from the diagram"), std::string::npos) << fault.message;
  const double deadline = last_command + config.command_timeout;
  EXPECT_GT(driver_->first_stop_time(), deadline);
  EXPECT_LE(driver_->first_stop_time() - deadline, kPeriod + 1e-12);
  EXPECT_TRUE(robot_.secondary.WaitFor("stopj(2)\nend\n"));
}

TEST_F(UrRobotDriverTest, ConnectionDropLatchesAFaultAndStopsOverTheSecondaryInterface) {
  Connect();
  Step(measured_);
  robot_.rtde.Drop();
  Step(measured_, false);
  const HardwareFault fault = driver_->fault();
  ASSERT_TRUE(fault.active);
  EXPECT_EQ(fault.source, "robot");
  EXPECT_NE(fault.message.find("connection closed"), std::string::npos) << fault.message;
  EXPECT_EQ(driver_->first_stop_time(), *robot_.time);  // in the cycle that saw the drop
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));
}

TEST_F(UrRobotDriverTest, CommandsBeyondLimitsAreRefusedBeforeSending) {
  UrDriverConfig config = robot_.Config();
  config.limits.q_max[2] = 1.0;
  Connect(config);
  Step(measured_);
  ArmVector q = measured_;
  q[2] = 1.5;
  Step(q);
  HardwareFault fault = driver_->fault();
  ASSERT_TRUE(fault.active);
  EXPECT_EQ(fault.source, "limits");
  EXPECT_NE(fault.message.find("joint 2 position 1.5 rad is outside [-6.28"), std::string::npos) << fault.message;
  // Nothing carrying 1.5 reached the controller; the last package is the stop.
  for (const auto& in : robot_.rtde.WaitForInputs(3)) EXPECT_NE(Target(in, 2), 1.5);
  EXPECT_EQ(Sequence(robot_.rtde.inputs().back()), -1);
}

TEST_F(UrRobotDriverTest, VelocityAccelerationAndWorkspaceLimits) {
  {
    UrTestRobot robot;
    auto driver = robot.ConnectDriver(robot.Config());
    ArmVector q = ArmVector::Zero();
    q[1] = 0.01;  // 5 rad/s in one period
    driver->Command(q, ArmVector::Zero());
    EXPECT_NE(driver->fault().message.find("joint 1 velocity 5 rad/s"), std::string::npos) << driver->fault().message;
  }
  {
    UrTestRobot robot;
    UrDriverConfig config = robot.Config();
    config.limits.a_max = ArmVector::Constant(10.0);
    auto driver = robot.ConnectDriver(config);
    ArmVector q = ArmVector::Zero();
    q[4] = 0.0001;  // 0.05 rad/s from rest in 2 ms: 25 rad/s^2
    driver->Command(q, ArmVector::Zero());
    EXPECT_NE(driver->fault().message.find("joint 4 acceleration 25 rad/s^2 exceeds 10"), std::string::npos)
        << driver->fault().message;
  }
  {
    UrTestRobot robot;
    UrDriverConfig config = robot.Config();
    config.limits.workspace_min = Eigen::Vector3d(-1, -1, 0.05);
    // Only the box here: the jump below comes with no controller cycle in between, so it is one
    // cycle's step for the robot (far beyond any velocity limit).
    config.limits.v_max = ArmVector::Constant(INFINITY);
    config.limits.a_max = ArmVector::Constant(INFINITY);
    config.limits.tool_position = [](const ArmVector& q) { return Eigen::Vector3d(0.5, 0, 0.3 - q[1]); };
    auto driver = robot.ConnectDriver(config);
    ArmVector q = ArmVector::Zero();
    q[1] = 0.0;
    driver->Command(q, ArmVector::Zero());
    EXPECT_FALSE(driver->fault().active);
    *robot.time += 0.1;
    q[1] = 0.3;  // the tool leaves the box
    driver->Command(q, ArmVector::Zero());
    EXPECT_NE(driver->fault().message.find("tool position z = 0 m is outside the workspace box [0.05"), std::string::npos)
        << driver->fault().message;
  }
}

TEST_F(UrRobotDriverTest, AMoveStartingAfterAHoldIsDifferencedFromRest) {
  // The pick diagram holds the arm, then starts a move at the acceleration limit: legal, and
  // it must not look like a spike because the hold's periods were skipped in the difference.
  UrDriverConfig config = robot_.Config();
  config.limits.a_max = ArmVector::Constant(5.0);
  Connect(config);
  ArmVector q = ArmVector::Zero();
  for (int k = 0; k < 3; ++k) Step(q);
  for (int k = 1; k <= 5; ++k) {
    q[0] = 0.5 * 5.0 * std::pow(k * kPeriod, 2);
    Step(q);
    ASSERT_FALSE(driver_->fault().active) << "step " << k << ": " << driver_->fault().message;
  }
  // Still checked: twice the limit from rest after another hold is refused.
  for (int k = 0; k < 3; ++k) Step(q);
  q[0] += 0.5 * 10.0 * kPeriod * kPeriod * 2.5;
  Step(q);
  EXPECT_NE(driver_->fault().message.find("joint 0 acceleration"), std::string::npos) << driver_->fault().message;
}

TEST_F(UrRobotDriverTest, ASilenceDoesNotWidenWhatTheNextTargetMayChange) {
  // Cycles without a command (shorter than the command watchdog) leave the robot holding the
  // target: the next change happens in one cycle, so a jump 10 cycles' worth of the velocity
  // limit is refused, not spread over the silent cycles.
  UrDriverConfig config = robot_.Config();
  config.limits.v_max = ArmVector::Constant(1.0);
  config.command_timeout = 1.0;
  Connect(config);
  ArmVector q = ArmVector::Zero();
  for (int k = 0; k < 3; ++k) Step(q);
  for (int k = 0; k < 10; ++k) Step(std::nullopt);
  ASSERT_FALSE(driver_->fault().active) << driver_->fault().message;
  q[1] = 10.0 * 1.0 * kPeriod;
  Step(q);
  EXPECT_TRUE(driver_->fault().active);
  EXPECT_NE(driver_->fault().message.find("joint 1 velocity"), std::string::npos) << driver_->fault().message;
}

TEST_F(UrRobotDriverTest, TheClientsClockJitterIsNoAcceleration) {
  // A move at 4 rad/s^2 (limit 5), one target per controller cycle, with the client's steps
  // alternating 1 ms and 3 ms apart (a loaded machine): the robot still gets one target per
  // 2 ms cycle, so this is 4 rad/s^2 for it, not the spikes a wall-clock difference would see.
  UrDriverConfig config = robot_.Config();
  config.limits.a_max = ArmVector::Constant(5.0);
  Connect(config);
  ArmVector q = ArmVector::Zero();
  Step(q);
  for (int k = 1; k <= 30; ++k) {
    robot_.SendState(measured_);
    *robot_.time += k % 2 ? 0.001 : 0.003;
    q[2] = 0.5 * 4.0 * std::pow(k * kPeriod, 2);
    driver_->Command(q, ArmVector::Zero());
    driver_->Cycle();
    ASSERT_FALSE(driver_->fault().active) << "step " << k << ": " << driver_->fault().message;
  }
  EXPECT_EQ(robot_.rtde.WaitForInputCount(1 + 31).size(), 10u);  // every target reached the controller
}

TEST_F(UrRobotDriverTest, ProtectiveStopOfTheRobotLatchesAFault) {
  Connect();
  Step(measured_);
  robot_.SendState(measured_, /*safety_mode=*/3);
  driver_->Cycle();
  EXPECT_TRUE(driver_->fault().active);
  EXPECT_EQ(driver_->fault().message, "safety mode 3 (protective stop)");
}

TEST_F(UrRobotDriverTest, ResetIsNeededAndReArmsMotion) {
  UrDriverConfig config = robot_.Config();
  config.command_timeout = 0.004;
  Connect(config);
  Step(measured_);
  for (int k = 0; k < 4; ++k) Step(std::nullopt);
  ASSERT_TRUE(driver_->fault().active);
  const std::size_t sent = robot_.rtde.WaitForStopRequest().size();
  ASSERT_EQ(sent, 5u);  // initial, 3 targets, the stop
  Step(measured_);  // ignored while latched
  EXPECT_EQ(robot_.rtde.inputs().size(), sent);
  driver_->Reset();
  EXPECT_FALSE(driver_->fault().active);
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_servo():", 2));
  Step(measured_);
  const auto inputs = robot_.rtde.WaitForInputs(sent + 1);
  ASSERT_EQ(inputs.size(), sent + 1);
  EXPECT_GT(Sequence(inputs.back()), 0);
}

TEST_F(UrRobotDriverTest, BackgroundCyclingCatchesAHungDiagram) {
  // Real clock and the driver's own thread; only the outcome is asserted, not the timing.
  UrDriverConfig config = robot_.Config();
  config.state_wait = 0.0;
  config.command_timeout = 0.02;
  config.missed_state_cycles = 1000;  // this test's feeder is not real-time: only the diagram watchdog
  auto sink = std::make_shared<SecondaryInterface>("127.0.0.1", robot_.secondary.port(), 2.0);
  std::thread answer([&] {
    for (int i = 0; i < 2000 && !robot_.rtde.started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    robot_.SendState(measured_);
  });
  UrRobotDriver driver(config, sink, SteadyClock());
  driver.Connect();
  answer.join();
  driver.Command(measured_, ArmVector::Zero());
  driver.RunInBackground();
  // The controller keeps streaming; the diagram never commands again.
  for (int i = 0; i < 2500 && !driver.fault().active; ++i) {
    robot_.SendState(measured_);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  driver.StopBackground();
  ASSERT_TRUE(driver.fault().active);
  EXPECT_EQ(driver.fault().source, "watchdog");
  EXPECT_NE(driver.fault().message.find("no new command from the diagram"), std::string::npos) << driver.fault().message;
  EXPECT_FALSE(robot_.rtde.WaitForStopRequest().empty());
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop()"));
}

// movej against the controller of UrTestController, which executes it at the registers' speed.
class UrMoveJTest : public ::testing::Test {
 protected:
  void SetUp() override {
    q0_ << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
    controller_ = std::make_unique<testing::UrTestController>(&robot_, q0_);
    driver_ = robot_.ConnectDriver(robot_.Config(), q0_, controller_->clock());
  }
  UrTestRobot robot_;
  std::unique_ptr<UrRobotDriver> driver_;
  std::unique_ptr<testing::UrTestController> controller_;
  ArmVector q0_;
};

TEST_F(UrMoveJTest, MovesAtTheLimitedSpeedAndReturnsOnArrival) {
  ArmVector home = q0_;
  home[0] += 0.3;
  home[2] -= 0.15;
  const auto [v, a] = driver_->MoveJSpeeds(0.25);
  EXPECT_DOUBLE_EQ(v, 0.25 * driver_->config().limits.v_max.minCoeff());
  EXPECT_DOUBLE_EQ(a, 0.25 * driver_->config().limits.a_max.minCoeff());
  controller_->Run();
  driver_->MoveJ(home, 0.25);
  // The driver returned once the controller reported the arm at the target.
  EXPECT_EQ(driver_->movej_status(), MoveJStatus::kArrived);
  EXPECT_LE((driver_->state().q - home).cwiseAbs().maxCoeff(), driver_->config().movej_tolerance);
  // The controller finishes its profile (the driver returned within the arrival tolerance).
  for (int i = 0; i < 1000 && controller_->movejs().at(0).end_step < 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  controller_->Stop();
  const auto movejs = controller_->movejs();
  ASSERT_EQ(movejs.size(), 1u);
  EXPECT_LT((movejs[0].target - home).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(movejs[0].v, v);
  EXPECT_DOUBLE_EQ(movejs[0].a, a);
  ASSERT_GE(movejs[0].end_step, 0);
  // At v, a the leading joint (0.3 rad) needs 0.3 / v + v / a s of controller time.
  const double steps = static_cast<double>(movejs[0].end_step - movejs[0].start_step);
  EXPECT_NEAR(steps * kPeriod, 0.3 / v + v / a, 2 * kPeriod);
  EXPECT_FALSE(driver_->fault().active);
  // Every register package of the move had the movej mode, its v and a, and an advancing
  // sequence (the program's stall watchdog guards the move).
  const auto inputs = robot_.rtde.inputs();
  ASSERT_GT(inputs.size(), 100u);
  for (std::size_t i = 1; i < inputs.size(); ++i) {
    EXPECT_EQ(std::get<std::int32_t>(inputs[i][7]), 1) << i;
    EXPECT_EQ(Sequence(inputs[i]), static_cast<std::int32_t>(i)) << i;
    EXPECT_DOUBLE_EQ(std::get<double>(inputs[i][8]), v);
  }
  // Streaming afterwards starts from the arrived pose, in servo mode.
  robot_.SendState(home);
  driver_->Cycle();
  ArmVector q = home;
  q[0] += 1e-5;
  driver_->Command(q, ArmVector::Zero());
  driver_->Cycle();
  const auto last = robot_.rtde.WaitForInputCount(inputs.size() + 1);
  ASSERT_FALSE(last.empty());
  EXPECT_EQ(std::get<std::int32_t>(last[7]), 0);
  EXPECT_DOUBLE_EQ(Target(last, 0), q[0]);
  EXPECT_FALSE(driver_->fault().active) << driver_->fault().message;
}

TEST_F(UrMoveJTest, AProtectiveStopDuringTheMoveStopsItWithStopj) {
  ArmVector home = q0_;
  home[0] += 0.5;
  controller_->ProtectiveStopAt(60);
  controller_->Run();
  TRACEPICK_EXPECT_THROWS_MESSAGE(driver_->MoveJ(home, 0.25), std::runtime_error,
                                  "movej stopped by a fault (robot): safety mode 3 (protective stop)");
  EXPECT_EQ(driver_->movej_status(), MoveJStatus::kFailed);
  EXPECT_FALSE(robot_.rtde.WaitForStopRequest().empty());
  EXPECT_TRUE(robot_.secondary.WaitFor("stopj(2)\nend"));
  controller_->Stop();
  // The arm stopped short of the target.
  EXPECT_GT((controller_->q() - home).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(controller_->movejs().at(0).end_step, 0);
}

TEST_F(UrMoveJTest, AStopRequestedDuringTheMoveStopsTheController) {
  ArmVector home = q0_;
  home[1] += 0.4;
  controller_->Run();
  driver_->StartMoveJ(home, 0.5);
  for (int i = 0; i < 40; ++i) driver_->Cycle();
  EXPECT_EQ(driver_->movej_status(), MoveJStatus::kMoving);
  driver_->Fault("operator", "stop button");
  EXPECT_EQ(driver_->movej_status(), MoveJStatus::kFailed);
  EXPECT_TRUE(robot_.secondary.WaitFor("def tracepick_stop():"));
  ASSERT_FALSE(robot_.rtde.WaitForStopRequest().empty());
  for (int i = 0; i < 500 && !controller_->stop_seen(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_TRUE(controller_->stop_seen());
  controller_->Stop();
  EXPECT_GT((controller_->q() - home).cwiseAbs().maxCoeff(), 0.05);
}

TEST_F(UrMoveJTest, AStreamedTargetDuringTheMoveIsRefused) {
  ArmVector home = q0_;
  home[0] += 0.3;
  controller_->Run();
  driver_->StartMoveJ(home, 0.25);
  driver_->Cycle();
  driver_->Command(q0_, ArmVector::Zero());
  controller_->Stop();
  ASSERT_TRUE(driver_->fault().active);
  EXPECT_NE(driver_->fault().message.find("during a movej"), std::string::npos) << driver_->fault().message;
}

TEST_F(UrMoveJTest, TargetsBeyondTheLimitsAndBadSpeedsAreRefusedBeforeAnythingIsWritten) {
  const std::size_t before = robot_.rtde.input_count();
  TRACEPICK_EXPECT_THROWS_MESSAGE(driver_->MoveJ(q0_, 0.0), std::invalid_argument, "movej speed fraction 0.000000 is outside (0, 1]");
  TRACEPICK_EXPECT_THROWS_MESSAGE(driver_->MoveJ(q0_, 1.5), std::invalid_argument, "is outside (0, 1]");
  ArmVector nan = q0_;
  nan[3] = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(driver_->MoveJ(nan, 0.5), std::invalid_argument, "movej target joint 3 is not finite");
  EXPECT_FALSE(driver_->fault().active);
  ArmVector far = q0_;
  far[0] = 7.0;  // beyond +-2 pi
  TRACEPICK_EXPECT_THROWS_MESSAGE(driver_->MoveJ(far, 0.5), std::runtime_error,
                                  "movej refused: joint 0 target 7 rad is outside [-6.28319, 6.28319]");
  EXPECT_EQ(driver_->fault().source, "limits");
  // Nothing but the stop reached the controller.
  const auto inputs = robot_.rtde.WaitForStopRequest();
  EXPECT_EQ(inputs.size(), before + 1);
}

TEST_F(UrMoveJTest, APathLeavingTheWorkspaceIsRefused) {
  // The workspace check on a fake tool: x = q0, so the box [-0.5, 0.5] excludes q0 = 0.6 on the way.
  UrTestRobot robot;
  UrDriverConfig config = robot.Config();
  config.limits.tool_position = [](const ArmVector& q) { return Eigen::Vector3d(q[0], 0, 0); };
  config.limits.workspace_min = Eigen::Vector3d::Constant(-0.5);
  config.limits.workspace_max = Eigen::Vector3d::Constant(0.5);
  auto driver = robot.ConnectDriver(config, ArmVector::Zero());
  ArmVector target = ArmVector::Zero();
  target[0] = 0.8;
  TRACEPICK_EXPECT_THROWS_MESSAGE(driver->MoveJ(target, 0.5), std::runtime_error,
                                  "movej refused: the tool leaves the workspace box at 63.75 % of the path: axis x");
}

TEST_F(UrMoveJTest, AMovejFromAMovingArmIsRefused) {
  UrTestRobot robot;
  auto driver = robot.ConnectDriver(robot.Config(), ArmVector::Zero());
  ArmVector qd = ArmVector::Zero();
  qd[2] = 0.2;
  robot.SendState(ArmVector::Zero(), 1, qd);
  driver->Cycle();
  ASSERT_FALSE(driver->fault().active) << driver->fault().message;
  ArmVector target = ArmVector::Zero();
  target[0] = 0.3;
  TRACEPICK_EXPECT_THROWS_MESSAGE(driver->MoveJ(target, 0.5), std::runtime_error,
                                  "movej refused: the arm is moving (largest joint speed 0.2 rad/s");
  EXPECT_EQ(driver->fault().source, "limits");
}

TEST(UrScriptTest, MovejRunsInAThreadTheMainLoopWatches) {
  ServoScriptOptions o;
  o.sequence_register = 24;
  o.double_register_base = 24;
  const std::string s = GenerateServoScript(o);
  EXPECT_NE(s.find("mode = read_input_integer_register(25)"), std::string::npos);
  EXPECT_NE(s.find("movej_v = read_input_float_register(30)"), std::string::npos);
  EXPECT_NE(s.find("movej_a = read_input_float_register(31)"), std::string::npos);
  EXPECT_NE(s.find("movej(movej_q, a=movej_a, v=movej_v)"), std::string::npos);
  EXPECT_NE(s.find("movej_thread = run tracepick_movej()"), std::string::npos);
  EXPECT_NE(s.find("kill movej_thread\n  end\n  stopj(2)"), std::string::npos);  // a stop kills the movej first
  o.double_register_base = 41;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GenerateServoScript(o), std::invalid_argument, "double_register_base = 41 is outside [0, 40]");
}

TEST(SecondaryInterfaceTest, ReconnectsWhenTheControllerClosedTheConnection) {
  std::string received;
  TcpListener listener(0);
  SecondaryInterface secondary("127.0.0.1", listener.port(), 2.0);
  secondary.SendScript("def a():\nend\n");
  {
    TcpConnection c = listener.Accept(2.0);
    char buffer[256];
    const std::size_t n = c.Receive(buffer, sizeof buffer, 2.0);
    received.assign(buffer, n);
  }  // the controller closes the connection (as it does on a restart)
  EXPECT_EQ(received, "def a():\nend\n");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // The first send may still succeed into the closed socket; the program must arrive anyway.
  std::thread sender([&] {
    secondary.SendScript("def b():\nend\n");
    secondary.SendScript("def b():\nend\n");
  });
  TcpConnection c = listener.Accept(2.0);
  char buffer[256];
  const std::size_t n = c.Receive(buffer, sizeof buffer, 2.0);
  sender.join();
  const std::string b = "def b():\nend\n";
  EXPECT_EQ(std::string(buffer, n).substr(0, b.size()), b);
}

TEST(UrScriptTest, TheProgramHasItsOwnStallWatchdog) {
  ServoScriptOptions o;
  o.sequence_register = 24;
  o.double_register_base = 24;
  o.stalled_cycles = 3;
  const std::string s = GenerateServoScript(o);
  EXPECT_NE(s.find("seq = read_input_integer_register(24)"), std::string::npos);
  EXPECT_NE(s.find("read_input_float_register(29)"), std::string::npos);
  EXPECT_NE(s.find("if missed > 3:"), std::string::npos);
  EXPECT_NE(s.find("if seq < 0:"), std::string::npos);
  EXPECT_EQ(s.substr(s.size() - 4), "end\n");
}

TEST(UrScriptTest, OptionsAreValidated) {
  ServoScriptOptions o;
  o.lookahead_time = 0.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GenerateServoScript(o), std::invalid_argument, "lookahead_time = 0.5 is outside [0.03, 0.2]");
  UrDriverConfig c;
  c.command_timeout = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(UrRobotDriver(c, std::make_shared<SecondaryInterface>("127.0.0.1")),
                                  std::invalid_argument, "command_timeout must be > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(UrRobotDriver(UrDriverConfig{}, nullptr), std::invalid_argument, "no script sink");
}

}  // namespace
}  // namespace tracepick::hardware
