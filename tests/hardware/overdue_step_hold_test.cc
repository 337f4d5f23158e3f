#include "tracepick/plants/hardware/overdue_step_hold.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::hardware {
namespace {

class CountingRobot final : public RobotInterface {
 public:
  void Connect() override {}
  void Command(const plants::ArmVector& q, const plants::ArmVector& qd) override {
    std::lock_guard<std::mutex> lock(mutex);
    last_q = q;
    last_qd = qd;
    ++commands;
  }
  void Cycle() override { ++cycles; }
  RobotState state() const override { return {}; }
  HardwareFault fault() const override { return {}; }
  void Fault(const std::string&, const std::string&) override {}
  void Reset() override {}
  std::mutex mutex;
  plants::ArmVector last_q{plants::ArmVector::Zero()}, last_qd{plants::ArmVector::Constant(9.0)};
  std::atomic<int> commands{0}, cycles{0};
};

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

TEST(OverdueStepHoldTest, AStepWithinItsGraceIsLeftAlone) {
  CountingRobot robot;
  OverdueStepHold hold(robot, true, 0.002, /*grace=*/0.5, 1.0);
  for (int i = 0; i < 100; ++i) {
    hold.Begin(plants::ArmVector::Zero());
    hold.End();
  }
  EXPECT_EQ(hold.holds(), 0);
  EXPECT_EQ(robot.commands, 0);
}

TEST(OverdueStepHoldTest, ALongStepHoldsTheLastTargetAndCyclesWhenThePlantWould) {
  for (const bool cycle_robot : {true, false}) {
    CountingRobot robot;
    OverdueStepHold hold(robot, cycle_robot, 0.002, 0.003, 10.0);
    plants::ArmVector q;
    q << 0.1, -1.2, 1.4, -1.8, -1.57, 0.3;
    hold.Begin(q);
    Sleep(0.1);
    hold.End();
    const long holds = hold.holds();
    ASSERT_GE(holds, 1);
    EXPECT_EQ(robot.commands, holds);
    EXPECT_EQ(robot.cycles, cycle_robot ? holds : 0);
    std::lock_guard<std::mutex> lock(robot.mutex);
    EXPECT_EQ(robot.last_q, q);
    EXPECT_EQ(robot.last_qd, plants::ArmVector::Zero());  // a hold, not a motion
  }
}

TEST(OverdueStepHoldTest, AMovingReferenceIsNeverHeld) {
  CountingRobot robot;
  OverdueStepHold hold(robot, true, 0.002, 0.001, 10.0);
  hold.Begin(plants::ArmVector::Zero(), /*at_rest=*/false);
  Sleep(0.05);
  hold.End();
  EXPECT_EQ(hold.holds(), 0);
  EXPECT_EQ(robot.commands, 0);
}

TEST(OverdueStepHoldTest, GivesUpAfterMaxHoldSoAHungDiagramStillTripsTheWatchdogs) {
  CountingRobot robot;
  OverdueStepHold hold(robot, false, 0.002, 0.001, /*max_hold=*/0.02);
  hold.Begin(plants::ArmVector::Zero());
  Sleep(0.3);
  const long holds = hold.holds();
  // At most one hold per period inside [grace, max_hold]; none in the 280 ms after it.
  EXPECT_LE(holds, 11);
  Sleep(0.05);
  EXPECT_EQ(hold.holds(), holds);
  hold.End();
}

TEST(OverdueStepHoldTest, BadArgumentsNameTheField) {
  CountingRobot robot;
  TRACEPICK_EXPECT_THROWS_MESSAGE(OverdueStepHold(robot, false, 0.0, 0.003, 1.0), std::invalid_argument,
                                  "OverdueStepHold: period 0.000000 must be > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(OverdueStepHold(robot, false, 0.002, 0.003, -1.0), std::invalid_argument,
                                  "OverdueStepHold: max_hold -1.000000 must be > 0");
}

}  // namespace
}  // namespace tracepick::hardware
