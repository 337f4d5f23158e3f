#include "ur_test_robot.h"

#include <cmath>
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

void UrTestRobot::SendState(const plants::ArmVector& q, std::int32_t safety_mode, const plants::ArmVector& qd) {
  std::array<double, 6> a{}, v{}, pose{0.5, 0.1, 0.4, 0, 3.14, 0};
  for (int i = 0; i < 6; ++i) {
    a[i] = q[i];
    v[i] = qd[i];
  }
  controller_time += 0.002;
  rtde.SendOutputs({controller_time, a, v, pose, std::int32_t{7}, safety_mode});
}

std::unique_ptr<UrRobotDriver> UrTestRobot::ConnectDriver(UrDriverConfig config, const plants::ArmVector& q0,
                                                          Clock driver_clock) {
  auto sink = std::make_shared<SecondaryInterface>("127.0.0.1", secondary.port(), 2.0);
  auto driver = std::make_unique<UrRobotDriver>(std::move(config), sink, driver_clock ? driver_clock : clock());
  // Connect blocks until the first state package: answer it once the controller started.
  auto connecting = std::async(std::launch::async, [&] { driver->Connect(); });
  for (int i = 0; i < 500 && !rtde.started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (rtde.started()) SendState(q0);
  connecting.get();
  return driver;
}

}  // namespace tracepick::hardware::testing

namespace tracepick::hardware::testing {
namespace {
constexpr double kStep = 0.002;

// Distance along a trapezoidal (or triangular) profile of peak speed v and acceleration a over
// total distance d, t s after the start, and its speed.
std::pair<double, double> Profile(double d, double v, double a, double t) {
  const double t_acc = v / a;
  double t_total, cruise_v = v;
  if (d <= v * t_acc) {  // never reaches v
    const double tp = std::sqrt(d / a);
    t_total = 2 * tp;
    cruise_v = a * tp;
    if (t >= t_total) return {d, 0.0};
    if (t <= tp) return {0.5 * a * t * t, a * t};
    const double r = t_total - t;
    return {d - 0.5 * a * r * r, a * r};
  }
  t_total = d / v + t_acc;
  if (t >= t_total) return {d, 0.0};
  if (t <= t_acc) return {0.5 * a * t * t, a * t};
  if (t <= t_total - t_acc) return {0.5 * a * t_acc * t_acc + cruise_v * (t - t_acc), cruise_v};
  const double r = t_total - t;
  return {d - 0.5 * a * r * r, a * r};
}

}  // namespace

UrTestController::UrTestController(UrTestRobot* robot, const plants::ArmVector& q0)
    : robot_(robot), q_(q0), qd_(plants::ArmVector::Zero()) {}

UrTestController::~UrTestController() { Stop(); }

void UrTestController::Step() {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t n = robot_->rtde.input_count();
  const bool fresh = n > inputs_seen_;
  inputs_seen_ = n;
  const bool protective = protective_stop_at_ >= 0 && step_ >= protective_stop_at_;
  // Field layout of the driver's input recipe: 6 targets, sequence, mode, movej v, movej a.
  if (fresh && n > 1 && !stopped_ && !protective) {
    const std::vector<RtdeValue> in = robot_->rtde.WaitForInputCount(n, 0.0);
    plants::ArmVector target;
    for (int i = 0; i < 6; ++i) target[i] = std::get<double>(in[static_cast<std::size_t>(i)]);
    const std::int32_t seq = std::get<std::int32_t>(in[6]);
    const std::int32_t mode = in.size() > 7 ? std::get<std::int32_t>(in[7]) : 0;
    if (seq < 0) {
      stopped_ = true;
    } else if (mode > 0 && mode != mode_) {
      MoveJSeen m;
      m.start = q_;
      m.target = target;
      m.v = std::get<double>(in[8]);
      m.a = std::get<double>(in[9]);
      m.start_step = step_;
      movejs_.push_back(m);
      movej_time_ = 0;
      mode_ = mode;
    } else if (mode == 0 && seq > 0) {
      qd_ = (target - q_) / kStep;
      q_ = target;
      mode_ = 0;
    }
  }
  if (stopped_ || protective) {
    qd_.setZero();
  } else if (mode_ > 0 && !movejs_.empty() && movejs_.back().end_step < 0) {
    MoveJSeen& m = movejs_.back();
    const plants::ArmVector delta = m.target - m.start;
    const double d = delta.cwiseAbs().maxCoeff();
    movej_time_ += kStep;
    const auto [s, sd] = d > 0 ? Profile(d, m.v, m.a, movej_time_) : std::pair<double, double>{0.0, 0.0};
    q_ = d > 0 ? plants::ArmVector(m.start + delta * (s / d)) : m.target;
    qd_ = d > 0 ? plants::ArmVector(delta * (sd / d)) : plants::ArmVector::Zero();
    if (s >= d) {
      q_ = m.target;
      qd_.setZero();
      m.end_step = step_;
    }
  } else if (!fresh) {
    qd_.setZero();  // servo: no new target, the arm holds
  }
  ++step_;
  robot_->SendState(q_, protective ? 3 : 1, qd_);
  time_->store(time_->load() + kStep);  // only this thread writes it
}

void UrTestController::Run() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] {
    while (!stop_ && !robot_->rtde.started()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    while (!stop_) {
      try {
        Step();
      } catch (const std::exception&) {
        return;  // the client is gone
      }
      std::size_t seen;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        seen = inputs_seen_;
      }
      robot_->rtde.WaitForInputCount(seen + 1, 0.002);
    }
  });
}

void UrTestController::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

plants::ArmVector UrTestController::q() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return q_;
}
std::vector<MoveJSeen> UrTestController::movejs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return movejs_;
}
std::int64_t UrTestController::steps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return step_;
}
bool UrTestController::stop_seen() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stopped_;
}

}  // namespace tracepick::hardware::testing
