#include "ur_test_robot.h"

#include <future>

namespace tracepick::hardware::testing {

UrTestRobot::UrTestRobot() {
  rtde.variables = {{"timestamp", RtdeType::kDouble},     {"actual_q", RtdeType::kVector6d},
                    {"actual_qd", RtdeType::kVector6d},   {"actual_TCP_pose", RtdeType::kVector6d},
                    {"robot_mode", RtdeType::kInt32},     {"safety_mode", RtdeType::kInt32}};
  for (int i = 0; i < 24; ++i) rtde.variables["input_double_register_" + std::to_string(i)] = RtdeType::kDouble;
  for (int i = 0; i < 24; ++i) rtde.variables["input_int_register_" + std::to_string(i)] = RtdeType::kInt32;
}

UrDriverConfig UrTestRobot::Config() const {
  UrDriverConfig c;
  c.host = "127.0.0.1";
  c.rtde_port = rtde.port();
  c.control_period = 0.002;
  c.state_wait = 0.2;
  c.io_timeout = 2.0;
  return c;
}

void UrTestRobot::SendState(const plants::ArmVector& q, std::int32_t safety_mode) {
  std::array<double, 6> a{}, zero{}, pose{0.5, 0.1, 0.4, 0, 3.14, 0};
  for (int i = 0; i < 6; ++i) a[i] = q[i];
  controller_time += 0.002;
  rtde.SendOutputs({controller_time, a, zero, pose, std::int32_t{7}, safety_mode});
}

std::unique_ptr<UrRobotDriver> UrTestRobot::ConnectDriver(UrDriverConfig config, const plants::ArmVector& q0) {
  auto sink = std::make_shared<SecondaryInterface>("127.0.0.1", secondary.port(), 2.0);
  auto driver = std::make_unique<UrRobotDriver>(std::move(config), sink, clock());
  // Connect blocks until the first state package: answer it once the controller started.
  auto connecting = std::async(std::launch::async, [&] { driver->Connect(); });
  for (int i = 0; i < 500 && !rtde.started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (rtde.started()) SendState(q0);
  connecting.get();
  return driver;
}

}  // namespace tracepick::hardware::testing
