#include "tracepick/plants/hardware/port_recorder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "tracepick/plants/hardware/hardware_fault.h"
#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::hardware {
namespace {

TEST(PortRecorderTest, WritesOneJsonLinePerPublish) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("tracepick_record_" + std::to_string(getpid()) + ".jsonl")).string();
  {
    PortRecorder recorder(path, 0.01);
    systems::testing::PortHarness h(recorder);
    Eigen::VectorXd q(6);
    q << 1, 2, 3, 4, 5, 6;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0.5, 0, 0.2);
    HardwareFault f;
    f.active = true;
    f.source = "watchdog";
    f.message = "no RTDE state package for 3 cycles";
    plants::GripperState g;
    g.sealed = true;
    h.Fix("joint_position", q).Fix("joint_velocity", Eigen::VectorXd(Eigen::VectorXd::Zero(6)));
    h.Fix("X_R_tcp", X).Fix("gripper_state", g).Fix("fault", f);
    h.SetTime(0.01);
    ASSERT_TRUE(h.Publish().succeeded());
    h.SetTime(0.02);
    ASSERT_TRUE(h.Publish().succeeded());
  }
  std::ifstream in(path);
  std::string line;
  std::vector<nlohmann::json> lines;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  std::filesystem::remove(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_DOUBLE_EQ(lines[1]["t"].get<double>(), 0.02);
  EXPECT_EQ(lines[0]["joint_position"].get<std::vector<double>>(), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_DOUBLE_EQ(lines[0]["X_R_tcp"][12].get<double>(), 0.5);  // column-major: translation x
  EXPECT_TRUE(lines[0]["gripper_state"]["sealed"].get<bool>());
  EXPECT_EQ(lines[0]["fault"]["source"], "watchdog");
}

TEST(PortRecorderTest, AppendKeepsWhatAnEarlierRecorderWrote) {
  // A run records each cycle with a new recorder (a new diagram): one log for the whole run.
  const std::string path =
      (std::filesystem::temp_directory_path() / ("tracepick_record_append_" + std::to_string(getpid()) + ".jsonl")).string();
  auto record = [&](bool append, double t) {
    PortRecorder recorder(path, 0.01, append);
    systems::testing::PortHarness h(recorder);
    h.Fix("joint_position", Eigen::VectorXd(Eigen::VectorXd::Zero(6)))
        .Fix("joint_velocity", Eigen::VectorXd(Eigen::VectorXd::Zero(6)));
    h.Fix("X_R_tcp", Eigen::Isometry3d::Identity()).Fix("gripper_state", plants::GripperState{}).Fix("fault", HardwareFault{});
    h.SetTime(t);
    ASSERT_TRUE(h.Publish().succeeded());
  };
  auto times = [&] {
    std::vector<double> out;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line)["t"].get<double>());
    return out;
  };
  record(false, 0.01);
  record(true, 0.02);
  EXPECT_EQ(times(), (std::vector<double>{0.01, 0.02}));
  record(false, 0.03);  // the default replaces the log
  EXPECT_EQ(times(), (std::vector<double>{0.03}));
  std::filesystem::remove(path);
}

TEST(PortRecorderTest, UnwritablePathIsAClearError) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(PortRecorder("/nonexistent-dir/x.jsonl", 0.1), std::runtime_error,
                                  "cannot open '/nonexistent-dir/x.jsonl'");
}

}  // namespace
}  // namespace tracepick::hardware
