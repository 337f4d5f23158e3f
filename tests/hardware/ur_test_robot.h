#pragma once

#include <memory>

#include "rtde_test_server.h"
#include "script_recorder.h"
#include "tracepick/plants/hardware/ur_robot_driver.h"

namespace tracepick::hardware::testing {

/// A UR controller on loopback for driver tests: the RTDE server with the variables the driver
/// uses, the secondary-interface recorder, and a manual clock.
struct UrTestRobot {
  UrTestRobot();
  /// A driver config pointing at the peers (500 Hz, waits up to 0.2 s for expected packages).
  UrDriverConfig Config() const;
  /// Sends one state package.
  void SendState(const plants::ArmVector& q, std::int32_t safety_mode = 1);
  /// A driver connected to the peers (the test thread answers the first state package).
  std::unique_ptr<UrRobotDriver> ConnectDriver(UrDriverConfig config,
                                               const plants::ArmVector& q0 = plants::ArmVector::Zero());

  RtdeTestServer rtde;
  ScriptRecorder secondary;
  std::shared_ptr<double> time = std::make_shared<double>(0.0);
  Clock clock() const {
    auto t = time;
    return [t] { return *t; };
  }
  double controller_time = 0;
};

}  // namespace tracepick::hardware::testing
