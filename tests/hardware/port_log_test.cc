// The port log (port_log.h): what PortRecorder writes reads back (format 2 with the commands,
// format 1 without), bad logs are clear errors naming the line; RecordedCell's timing rule and
// divergence report at port level.

#include "tracepick/plants/hardware/port_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tracepick/plants/hardware/port_recorder.h"
#include "tracepick/plants/hardware/recorded_cell.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::hardware {
namespace {

namespace fs = std::filesystem;
using plants::ArmVector;

class PortLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() / ("tracepick_port_log_" + std::to_string(::getpid()) + "_" +
                                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".jsonl"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  void Write(const std::string& text) { std::ofstream(path_) << text; }
  // A recorded line (PortRecorder, commands connected unless `commands` is false).
  void Record(double t, const ArmVector& q, const ArmVector& q_cmd, bool append, bool commands = true) {
    PortRecorder recorder(path_, 0.002, append);
    systems::testing::PortHarness h(recorder);
    h.Fix("joint_position", Eigen::VectorXd(q)).Fix("joint_velocity", Eigen::VectorXd(Eigen::VectorXd::Zero(6)));
    plants::GripperState g;
    g.vacuum_level = 0.7;
    g.sealed = true;
    g.pad = plants::PadSize::kMedium;
    h.Fix("X_R_tcp", Eigen::Isometry3d::Identity()).Fix("gripper_state", g).Fix("fault", HardwareFault{});
    if (commands) {
      plants::GripperCommand c;
      c.activate_module = true;
      c.module_strength = 200;
      h.Fix("joint_position_command", Eigen::VectorXd(q_cmd)).Fix("gripper_command", c);
    }
    h.SetTime(t);
    ASSERT_TRUE(h.Publish().succeeded());
  }
  std::string path_;
};

const char* kLine =
    R"({"t": 0.0, "joint_position": [0,0,0,0,0,0], "joint_velocity": [0,0,0,0,0,0], "X_R_tcp": [],)"
    R"( "gripper_state": {"jaw_width_m": 0, "jaw_force_n": 0, "object_detected": false, "vacuum_on": false,)"
    R"( "sealed": false, "vacuum_level": 0, "pad": "L"}, "fault": {"active": false, "source": "", "message": "", "time": 0}})";

TEST_F(PortLogTest, WhatTheRecorderWritesReadsBackWithTheCommands) {
  ArmVector q = ArmVector::LinSpaced(6, 0.1, 0.6), c = ArmVector::LinSpaced(6, 1.1, 1.6);
  Record(0.0, q, c, false);
  Record(0.002, q, c, true);
  const std::vector<PortLogLine> log = LoadPortLog(path_);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_DOUBLE_EQ(log[1].t, 0.002);
  EXPECT_EQ(log[0].q, q);
  ASSERT_TRUE(log[0].q_command.has_value());
  EXPECT_EQ(*log[0].q_command, c);
  ASSERT_TRUE(log[0].gripper_command.has_value());
  EXPECT_TRUE(log[0].gripper_command->activate_module);
  EXPECT_EQ(log[0].gripper_command->module_strength, 200);
  EXPECT_TRUE(log[0].gripper.sealed);
  EXPECT_DOUBLE_EQ(log[0].gripper.vacuum_level, 0.7);
  EXPECT_EQ(log[0].gripper.pad, plants::PadSize::kMedium);
}

TEST_F(PortLogTest, AFormatOneLogWithoutCommandsStillReads) {
  Record(0.0, ArmVector::Zero(), ArmVector::Zero(), false, /*commands=*/false);
  const std::vector<PortLogLine> log = LoadPortLog(path_);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_FALSE(log[0].q_command.has_value());
  EXPECT_FALSE(log[0].gripper_command.has_value());
  RecordedCell cell(log, 0.002);
  EXPECT_FALSE(cell.divergence().commands_recorded);
}

TEST_F(PortLogTest, BadLogsNameTheLineAndWhatIsWrong) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog("/nonexistent/ports.jsonl"), std::runtime_error,
                                  "/nonexistent/ports.jsonl: cannot open the port log");
  Write("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, "the port log has no lines");
  Write(std::string(kLine) + "\n{\"t\": 0.002, \n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, path_ + ":2: malformed JSON");
  std::string short_q = kLine;
  short_q.replace(short_q.find("[0,0,0,0,0,0]"), 13, "[0,0,0]");
  Write(std::string(kLine) + "\n" + kLine + "\n" + short_q + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error,
                                  path_ + ":3: 'joint_position' must be an array of 6 numbers, got 3 entries");
  std::string later = kLine;
  later.replace(later.find("\"t\": 0.0"), 8, "\"t\": 0.5");
  Write(later + "\n" + kLine + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, path_ + ":2: time goes backwards: t = 0 s after 0.5 s");
  std::string no_fault = kLine;
  no_fault = no_fault.substr(0, no_fault.find(", \"fault\"")) + "}";
  Write(no_fault + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, path_ + ":1: missing field 'fault'");
  std::string bad_pad = kLine;
  bad_pad.replace(bad_pad.find("\"pad\": \"L\""), 10, "\"pad\": \"XL\"");
  Write(bad_pad + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, path_ + ":1: 'gripper_state.pad'");
  std::string with_cmd = kLine;
  with_cmd.insert(with_cmd.size() - 1, ", \"joint_position_command\": [0,0,0,0,0,0]");
  Write(std::string(kLine) + "\n" + with_cmd + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, path_ + ":2: mixes lines with and without");
  std::string bad_cmd = kLine;
  bad_cmd.insert(bad_cmd.size() - 1, ", \"joint_position_command\": [0,0,0,0,0,0,0]");
  Write(bad_cmd + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error,
                                  ":1: 'joint_position_command' must be an array of 6 numbers, got 7 entries");
  // Format 2 logs both commands, each within table 4.2.
  Write(with_cmd + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error,
                                  ":1: has one of joint_position_command and gripper_command without the other");
  std::string fast = with_cmd;
  fast.insert(fast.size() - 1,
              ", \"gripper_command\": {\"inside_grip\": false, \"outside_grip\": false, \"speed_mm_s\": 500, "
              "\"force_n\": 5, \"distance_mm\": 40, \"activate_module\": false, \"module_strength\": 255, \"pad\": \"L\"}");
  Write(fast + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, ":1: gripper_command: ");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPortLog(path_), std::runtime_error, "speed_mm_s");
}

// The timing rule: the update at t reads the line at t + h (the first of equal times) and
// compares its command with the line at t (the last of equal times).
TEST(RecordedCellTest, ReplaysTheLogByTheRecordersTimingAndReportsTheFirstDivergence) {
  std::vector<PortLogLine> log;
  auto line = [&](double t, double q0, double cmd0) {
    PortLogLine l;
    l.t = t;
    l.q[0] = q0;
    l.q_command = ArmVector::Zero();
    (*l.q_command)[0] = cmd0;
    l.gripper_command = plants::GripperCommand{};
    log.push_back(l);
  };
  const double h = 0.002;
  line(0.0, 0.0, 0.10);
  line(h, 1.0, 0.11);
  line(2 * h, 2.0, 0.12);  // the end of a cycle ...
  line(2 * h, 2.5, 0.20);  // ... and the next one's initialization line
  line(3 * h, 3.0, 0.21);
  RecordedCell cell(log, h, 1e-6);
  EXPECT_DOUBLE_EQ(cell.state().q[0], 0.0);  // before any update: the first line
  ArmVector q = ArmVector::Zero();
  cell.BeginStep(0.0);
  q[0] = 0.10;
  cell.Command(q, ArmVector::Zero());
  cell.Cycle();
  EXPECT_DOUBLE_EQ(cell.state().q[0], 1.0);
  cell.BeginStep(h);
  q[0] = 0.11;
  cell.Command(q, ArmVector::Zero());
  cell.Cycle();
  EXPECT_DOUBLE_EQ(cell.state().q[0], 2.0);  // the first line at 2h
  cell.BeginStep(2 * h);
  q[0] = 0.20;  // the last line at 2h: the new cycle's command
  cell.Command(q, ArmVector::Zero());
  EXPECT_FALSE(cell.divergence().diverged());
  cell.Cycle();
  EXPECT_DOUBLE_EQ(cell.state().q[0], 3.0);
  cell.BeginStep(3 * h);
  q[0] = 0.25;
  cell.Command(q, ArmVector::Zero());
  plants::GripperCommand g;
  g.activate_module = true;
  cell.Command(g);
  cell.Cycle();
  EXPECT_DOUBLE_EQ(cell.state().q[0], 3.0);  // past the end: the last line holds
  const ReplayDivergence d = cell.divergence();
  EXPECT_EQ(d.compared, 4);
  ASSERT_TRUE(d.joint_diverged);
  EXPECT_DOUBLE_EQ(d.joint_time, 3 * h);
  EXPECT_EQ(d.joint, 0);
  EXPECT_DOUBLE_EQ(d.joint_recorded, 0.21);
  EXPECT_DOUBLE_EQ(d.joint_replayed, 0.25);
  EXPECT_NEAR(d.joint_magnitude, 0.04, 1e-12);
  ASSERT_TRUE(d.gripper_diverged);
  EXPECT_EQ(d.gripper_field, "activate_module");
  EXPECT_EQ(d.gripper_recorded, "false");
  EXPECT_EQ(d.gripper_replayed, "true");
  // The run's end latches locally; the recorded fault would come first.
  cell.Fault("run", "the run ended");
  EXPECT_EQ(cell.fault().source, "run");
  TRACEPICK_EXPECT_THROWS_MESSAGE(RecordedCell({}, h), std::invalid_argument, "the log has no lines");
  TRACEPICK_EXPECT_THROWS_MESSAGE(RecordedCell(log, 0.0), std::invalid_argument, "control_period 0.000000 must be > 0");
}

}  // namespace
}  // namespace tracepick::hardware
