#include "tracepick/plants/hardware/modbus_gripper.h"

#include <gtest/gtest.h>
#include <modbus/modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "modbus_test_server.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::hardware {
namespace {

using testing::ModbusTestServer;

ModbusGripperConfig Config(int port) {
  ModbusGripperConfig c;
  c.port = port;
  c.timeout = 0.2;
  return c;
}

TEST(ModbusGripperTest, GoalFieldsLandInTheMappedRegisters) {
  ModbusTestServer server;
  ModbusGripper gripper(Config(server.port()));
  plants::GripperCommand c;
  c.outside_grip = true;
  c.speed_mm_s = 120;
  c.force_n = 7;
  c.distance_mm = 12;
  c.activate_module = true;
  c.module_strength = 200;
  c.pad = plants::PadSize::kSmall;
  gripper.Command(c);
  EXPECT_EQ(server.holding(0), 0);
  EXPECT_EQ(server.holding(1), 1);
  EXPECT_EQ(server.holding(2), 120);
  EXPECT_EQ(server.holding(3), 7);
  EXPECT_EQ(server.holding(4), 12);
  EXPECT_EQ(server.holding(5), 1);
  EXPECT_EQ(server.holding(6), 200);
  EXPECT_EQ(server.holding(7), 2);
  EXPECT_EQ(server.holding(8), 1);  // goal sequence
  EXPECT_EQ(server.writes(), 2);    // one block write + the sequence
  gripper.Command(c);               // same goal: nothing sent
  EXPECT_EQ(server.writes(), 2);
  c.distance_mm = 0;
  gripper.Command(c);
  EXPECT_EQ(server.holding(4), 0);
  EXPECT_EQ(server.holding(8), 2);
}

TEST(ModbusGripperTest, NonContiguousMapWritesFieldByField) {
  ModbusTestServer server;
  ModbusGripperConfig config = Config(server.port());
  config.map.force_n = 50;
  config.map.goal_sequence = -1;
  ModbusGripper gripper(config);
  plants::GripperCommand c;
  c.force_n = 9;
  gripper.Command(c);
  EXPECT_EQ(server.holding(50), 9);
  EXPECT_EQ(server.writes(), 8);
}

TEST(ModbusGripperTest, OutOfRangeGoalsAreRejectedBeforeSending) {
  ModbusTestServer server;
  ModbusGripper gripper(Config(server.port()));
  plants::GripperCommand c;
  c.speed_mm_s = 150;
  EXPECT_THROW(gripper.Command(c), std::invalid_argument);
  c.speed_mm_s = 60;
  c.force_n = 0;
  EXPECT_THROW(gripper.Command(c), std::invalid_argument);
  c.force_n = 5;
  c.inside_grip = c.outside_grip = true;
  EXPECT_THROW(gripper.Command(c), std::invalid_argument);
  EXPECT_EQ(server.writes(), 0);
}

TEST(ModbusGripperTest, StatusIsScaledAndSealUsesHysteresis) {
  ModbusTestServer server;
  ModbusGripper gripper(Config(server.port()));
  server.SetInput(100, 255);  // 25.5 mm
  server.SetInput(101, 42);   // 4.2 N
  server.SetInput(103, 1);
  const std::vector<std::pair<int, bool>> levels{{500, false}, {650, true}, {450, true}, {390, false}, {550, false}, {600, true}};
  for (const auto& [level, sealed] : levels) {
    server.SetInput(102, static_cast<std::uint16_t>(level));
    const plants::GripperState s = gripper.Poll();
    EXPECT_EQ(s.sealed, sealed) << "vacuum level " << level;
    EXPECT_DOUBLE_EQ(s.vacuum_level, level * 1e-3);
    EXPECT_NEAR(s.jaw_width_m, 0.0255, 1e-12);
    EXPECT_NEAR(s.jaw_force_n, 4.2, 1e-12);
    EXPECT_TRUE(s.object_detected);
  }
}

TEST(ModbusGripperTest, TimeoutsThrowNamingTheRequest) {
  ModbusTestServer server;
  ModbusGripperConfig config = Config(server.port());
  config.timeout = 0.05;
  ModbusGripper gripper(config);
  server.respond = false;
  TRACEPICK_EXPECT_THROWS_MESSAGE(gripper.Poll(), GripperError, "reading status input registers 100-103 failed");
}

TEST(ModbusGripperTest, BadMapsAndUnreachableGrippersAreClearErrors) {
  GripperRegisterMap m;
  m.force_n = m.speed_mm_s;
  TRACEPICK_EXPECT_THROWS_MESSAGE(m.Validate(), std::invalid_argument, "goal fields 'speed_mm_s' and 'force_n' share address 2");
  GripperRegisterMap h;
  h.sealed_off = 0.7;
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Validate(), std::invalid_argument, "sealed_off 0.7");
  int port;
  {
    ModbusTestServer s;
    port = s.port();
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(ModbusGripper{Config(port)}, GripperError, "cannot connect");
}

}  // namespace
}  // namespace tracepick::hardware
