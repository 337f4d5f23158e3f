#include "tracepick/plants/hardware/tracepen_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tracepick/plants/hardware/cell_config_yaml.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::hardware {
namespace {

namespace fs = std::filesystem;

TEST(CellConfigTracePenTest, NoSectionMeansNoPen) {
  const CellHardwareConfig c = ParseCellConfig("robot: {host: a}", "cell.yaml", "/cell");
  EXPECT_EQ(c.tracepen.source, "none");
  EXPECT_EQ(c.pick_config, "");
}

TEST(CellConfigTracePenTest, ParsesUdpAndReplayWithPathsRelativeToTheCellFile) {
  const CellHardwareConfig udp = ParseCellConfig(
      "robot: {host: a}\n"
      "tracepen: {source: udp, address: 192.168.1.5, port: 5005, calibration: cal/pen.json, timeout: 0.2, poll_period: 0.004}\n"
      "pick_config: pick.yaml\n",
      "cell.yaml", "/cell");
  EXPECT_EQ(udp.tracepen.source, "udp");
  EXPECT_EQ(udp.tracepen.address, "192.168.1.5");
  EXPECT_EQ(udp.tracepen.port, 5005);
  EXPECT_EQ(udp.tracepen.calibration, "/cell/cal/pen.json");
  EXPECT_DOUBLE_EQ(udp.tracepen.timeout, 0.2);
  EXPECT_DOUBLE_EQ(udp.tracepen.poll_period, 0.004);
  EXPECT_EQ(udp.pick_config, "/cell/pick.yaml");
  const CellHardwareConfig replay = ParseCellConfig(
      "robot: {host: a}\ntracepen: {source: replay, replay: /rec/pen.csv, calibration: pen.json}\n", "cell.yaml", "/cell");
  EXPECT_EQ(replay.tracepen.replay, "/rec/pen.csv");  // absolute stays
  EXPECT_EQ(replay.tracepen.calibration, "/cell/pen.json");
}

TEST(CellConfigTracePenTest, MistakesNameTheKey) {
  auto parse = [](const std::string& pen) { return ParseCellConfig("robot: {host: a}\ntracepen: " + pen, "cell.yaml"); };
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: udp, port: 5005, calibration: c.json, rate: 9}"), std::invalid_argument,
                                  "cell.yaml: tracepen.rate: unknown key");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: bluetooth}"), std::invalid_argument,
                                  "cell.yaml: tracepen.source: 'bluetooth' is not none, udp or replay");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: udp, calibration: c.json}"), std::invalid_argument,
                                  "cell.yaml: tracepen.port: missing");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: udp, port: 70000, calibration: c.json}"), std::invalid_argument,
                                  "cell.yaml: tracepen.port: 70000 is not a UDP port (1-65535)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: udp, port: 5005}"), std::invalid_argument,
                                  "cell.yaml: tracepen.calibration: missing");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: replay, calibration: c.json}"), std::invalid_argument,
                                  "cell.yaml: tracepen.replay: missing");
  // A key of the other source would be silently ignored: an error instead.
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: replay, replay: p.csv, port: 5005, calibration: c.json}"),
                                  std::invalid_argument, "cell.yaml: tracepen.port: only with source: udp (source is replay)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: udp, port: 5005, replay: p.csv, calibration: c.json}"),
                                  std::invalid_argument, "cell.yaml: tracepen.replay: only with source: replay (source is udp)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: replay, replay: p.csv, calibration: c.json, timeout: 0}"),
                                  std::invalid_argument, "cell.yaml: tracepen.timeout: 0.000000 must be > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(parse("{source: udp, port: x, calibration: c.json}"), std::invalid_argument,
                                  "cell.yaml: tracepen.port: cannot read 'x' as an integer");
}

class PenSourceFactoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tracepick_pen_factory_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "pen.json") << R"({"X_RP": [[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0.25], [0, 0, 0, 1]]})";
    std::ofstream(dir_ / "pen.csv") << "t,x,y,z,qw,qx,qy,qz,button\n0.0,0.1,0.2,0.3,1,0,0,0,0\n0.5,0.1,0.2,0.3,1,0,0,0,1\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  TracePenConfig Replay() const {
    TracePenConfig c;
    c.source = "replay";
    c.replay = (dir_ / "pen.csv").string();
    c.calibration = (dir_ / "pen.json").string();
    return c;
  }
  fs::path dir_;
};

TEST_F(PenSourceFactoryTest, ReplayMakesFreshBlocksWithThePenPortsAndTheCalibration) {
  PenSourceFactory factory(Replay());
  EXPECT_TRUE(factory.X_RP().translation().isApprox(Eigen::Vector3d(0.5, 0, 0.25)));
  auto a = factory.Make();
  auto b = factory.Make();
  EXPECT_NE(a.get(), b.get());
  systems::testing::PortHarness h(*a);
  h.SetTime(0.6);
  const auto& touch = h.Eval<tracepen::PenTouch>(tracepen::pen_ports::kTouch);
  EXPECT_EQ(touch.sequence, 1);
  EXPECT_TRUE(touch.X_PT.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_EQ(factory.bound_port(), 0);
}

TEST_F(PenSourceFactoryTest, UdpBindsOneSocketForAllItsBlocks) {
  TracePenConfig c = Replay();
  c.source = "udp";
  c.address = "127.0.0.1";
  c.port = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PenSourceFactory{c}, std::invalid_argument, "tracepen.port: -1 is not a UDP port");
  c.port = 0;  // ephemeral
  PenSourceFactory factory(c);
  ASSERT_GT(factory.bound_port(), 0);
  c.port = factory.bound_port();
  auto block = factory.Make();
  EXPECT_TRUE(block->HasOutputPort(tracepen::pen_ports::kTrackingValid));
  // The socket is exclusive: a second factory on the same port fails naming it.
  EXPECT_THROW(PenSourceFactory{c}, std::runtime_error);
}

TEST_F(PenSourceFactoryTest, MissingFilesAndSourceNoneAreClearErrors) {
  TracePenConfig none;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PenSourceFactory{none}, std::invalid_argument, "tracepen.source: none");
  TracePenConfig c = Replay();
  c.calibration = (dir_ / "missing.json").string();
  TRACEPICK_EXPECT_THROWS_MESSAGE(PenSourceFactory{c}, std::runtime_error, "missing.json");
  c = Replay();
  c.replay = (dir_ / "missing.csv").string();
  TRACEPICK_EXPECT_THROWS_MESSAGE(PenSourceFactory{c}, std::runtime_error, "missing.csv");
}

}  // namespace
}  // namespace tracepick::hardware
