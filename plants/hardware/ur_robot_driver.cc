#include "tracepick/plants/hardware/ur_robot_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace tracepick::hardware {
namespace {

const std::vector<std::string> kOutputs{"timestamp", "actual_q", "actual_qd", "actual_TCP_pose", "robot_mode",
                                        "safety_mode"};

const char* SafetyModeName(std::int32_t m) {
  switch (m) {
    case 1: return "normal";
    case 2: return "reduced";
    case 3: return "protective stop";
    case 4: return "recovery";
    case 5: return "safeguard stop";
    case 6: return "system emergency stop";
    case 7: return "robot emergency stop";
    case 8: return "violation";
    case 9: return "fault";
    default: return "unknown";
  }
}

plants::ArmVector ToArm(const RtdeValue& v, const char* name) {
  const auto* a = std::get_if<std::array<double, 6>>(&v);
  if (!a) throw RtdeError(std::string("UR driver: ") + name + " is not a VECTOR6D");
  plants::ArmVector out;
  for (int i = 0; i < 6; ++i) out[i] = (*a)[i];
  return out;
}

}  // namespace

UrRobotDriver::UrRobotDriver(UrDriverConfig config, std::shared_ptr<ScriptSink> script, Clock clock)
    : config_(std::move(config)), script_(std::move(script)), clock_(std::move(clock)) {
  if (!script_) throw std::invalid_argument("UrRobotDriver: no script sink (secondary interface) given");
  if (!(config_.control_period > 0)) throw std::invalid_argument("UrRobotDriver: control_period must be > 0");
  if (config_.missed_state_cycles < 1) throw std::invalid_argument("UrRobotDriver: missed_state_cycles must be >= 1");
  if (!(config_.command_timeout > 0)) throw std::invalid_argument("UrRobotDriver: command_timeout must be > 0");
  config_.limits.Validate();
  config_.script.control_period = config_.control_period;
  GenerateServoScript(config_.script);  // validates the script options now, not at Connect
}

UrRobotDriver::~UrRobotDriver() { StopBackground(); }

void UrRobotDriver::Connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  rtde_ = std::make_unique<RtdeClient>(config_.host, config_.rtde_port, config_.io_timeout);
  if (!rtde_->RequestProtocolVersion(2))
    throw RtdeError("UR driver: " + config_.host + " refused RTDE protocol version 2");
  const UrControlVersion v = rtde_->GetUrControlVersion();
  if (v.major < 3) throw RtdeError("UR driver: URControl " + std::to_string(v.major) + " is too old for RTDE");
  rtde_->SetupOutputs(kOutputs, 1.0 / config_.control_period);
  std::vector<std::string> inputs;
  for (int i = 0; i < 6; ++i) inputs.push_back("input_double_register_" + std::to_string(config_.script.double_register_base + i));
  inputs.push_back("input_int_register_" + std::to_string(config_.script.sequence_register));
  // Appended after the sequence, so fields 0-6 stay targets + sequence.
  inputs.push_back("input_int_register_" + std::to_string(config_.script.sequence_register + 1));  // mode
  inputs.push_back("input_double_register_" + std::to_string(config_.script.double_register_base + 6));  // movej v
  inputs.push_back("input_double_register_" + std::to_string(config_.script.double_register_base + 7));  // movej a
  input_recipe_ = rtde_->SetupInputs(inputs);
  // Registers first (sequence 0, targets 0, servo mode), so the program starts from known values.
  sequence_ = 0;
  movej_status_ = MoveJStatus::kNone;
  SendRegistersLocked(plants::ArmVector::Zero(), sequence_, 0, 0.0, 0.0);
  rtde_->Start();
  auto first = rtde_->ReceiveOutputs(std::max(config_.io_timeout, 3 * config_.control_period));
  if (!first) throw RtdeError("UR driver: no state package within " + std::to_string(config_.io_timeout) + " s of start");
  ParseStateLocked(*first);
  last_state_time_ = clock_();
  last_cycle_time_ = last_state_time_;
  missed_cycles_ = 0;
  has_command_ = false;
  script_->SendScript(GenerateServoScript(config_.script));
}

void UrRobotDriver::ParseStateLocked(const std::vector<RtdeValue>& values) {
  state_.controller_time = std::get<double>(values[0]);
  state_.q = ToArm(values[1], "actual_q");
  state_.qd = ToArm(values[2], "actual_qd");
  const plants::ArmVector pose = ToArm(values[3], "actual_TCP_pose");
  state_.tcp_pose = pose;
  state_.robot_mode = std::get<std::int32_t>(values[4]);
  state_.safety_mode = std::get<std::int32_t>(values[5]);
  ++state_.packages;
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(state_.q[i]) || !std::isfinite(state_.qd[i]))
      throw RtdeError("UR driver: state package with a non-finite actual_q/actual_qd of joint " + std::to_string(i));
}

void UrRobotDriver::SendRegistersLocked(const plants::ArmVector& q, std::int32_t sequence, std::int32_t mode, double v,
                                        double a) {
  std::vector<RtdeValue> values;
  for (int i = 0; i < 6; ++i) values.emplace_back(q[i]);
  values.emplace_back(sequence);
  values.emplace_back(mode);
  values.emplace_back(v);
  values.emplace_back(a);
  rtde_->SendInputs(input_recipe_, values);
}

std::pair<double, double> UrRobotDriver::MoveJSpeeds(double speed_fraction) const {
  if (!(speed_fraction > 0 && speed_fraction <= 1))
    throw std::invalid_argument("UR driver: movej speed fraction " + std::to_string(speed_fraction) + " is outside (0, 1]");
  const double v = speed_fraction * config_.limits.v_max.minCoeff();
  const double a = speed_fraction * config_.limits.a_max.minCoeff();
  if (!std::isfinite(v) || !std::isfinite(a))
    throw std::invalid_argument("UR driver: movej needs finite velocity and acceleration limits (limits.v_max, a_max)");
  return {v, a};
}

void UrRobotDriver::StartMoveJ(const plants::ArmVector& q, double speed_fraction) {
  const auto [v, a] = MoveJSpeeds(speed_fraction);
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q[i])) throw std::invalid_argument("UR driver: movej target joint " + std::to_string(i) + " is not finite");
  std::lock_guard<std::mutex> lock(mutex_);
  if (!rtde_) throw std::logic_error("UrRobotDriver: StartMoveJ before Connect");
  if (fault_.active) {
    movej_status_ = MoveJStatus::kFailed;
    return;  // no motion until Reset
  }
  // A movej starts from rest: switching modes under a moving arm would start the profile from a
  // speed movej does not plan for.
  if (state_.qd.cwiseAbs().maxCoeff() > config_.movej_rest_speed) {
    std::ostringstream s;
    s << "movej refused: the arm is moving (largest joint speed " << state_.qd.cwiseAbs().maxCoeff()
      << " rad/s, at rest below " << config_.movej_rest_speed << ")";
    movej_status_ = MoveJStatus::kFailed;
    LatchLocked("limits", s.str());
    return;
  }
  const RobotLimits& L = config_.limits;
  for (int i = 0; i < 6; ++i) {
    if (q[i] < L.q_min[i] || q[i] > L.q_max[i]) {
      std::ostringstream s;
      s << "movej refused: joint " << i << " target " << q[i] << " rad is outside [" << L.q_min[i] << ", " << L.q_max[i] << "]";
      movej_status_ = MoveJStatus::kFailed;
      LatchLocked("limits", s.str());
      return;
    }
  }
  if (L.tool_position) {
    // movej is linear in joint space: sample the tool along that path, every 0.01 rad of the
    // largest joint change (a 2 pi base turn in 32 steps would move the tool ~26 cm per step).
    const plants::ArmVector q0 = state_.q;
    const int kSamples = std::max(1, static_cast<int>(std::ceil((q - q0).cwiseAbs().maxCoeff() / 0.01)));
    for (int k = 0; k <= kSamples; ++k) {
      const double s = static_cast<double>(k) / kSamples;
      const plants::ArmVector qs = q0 + s * (q - q0);
      const Eigen::Vector3d p = L.tool_position(qs);
      for (int j = 0; j < 3; ++j) {
        if (!(p[j] >= L.workspace_min[j] && p[j] <= L.workspace_max[j])) {
          std::ostringstream m;
          m << "movej refused: the tool leaves the workspace box at " << 100 * s << " % of the path: axis " << "xyz"[j]
            << " = " << p[j] << " m is outside [" << L.workspace_min[j] << ", " << L.workspace_max[j] << "]";
          movej_status_ = MoveJStatus::kFailed;
          LatchLocked("limits", m.str());
          return;
        }
      }
    }
  }
  // The leading joint's trapezoid (or triangle) time: the deadline is twice that plus 1 s.
  const double d = (q - state_.q).cwiseAbs().maxCoeff();
  const double t = d > v * v / a ? d / v + v / a : 2 * std::sqrt(d / a);
  movej_q_ = q;
  movej_v_ = v;
  movej_a_ = a;
  movej_deadline_ = clock_() + 2 * t + 1.0;
  movej_id_ = movej_id_ == 0x7FFFFFFF ? 1 : movej_id_ + 1;
  movej_status_ = MoveJStatus::kMoving;
  movej_rest_since_ = -1;
  has_command_ = false;  // streaming restarts from where the movej left the arm
}

MoveJStatus UrRobotDriver::movej_status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return movej_status_;
}

void UrRobotDriver::MoveJ(const plants::ArmVector& q, double speed_fraction, const std::atomic<bool>* interrupt) {
  StartMoveJ(q, speed_fraction);
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (interrupt && interrupt->load()) LatchLocked("interrupted", "the movej was interrupted");
      if (!background_.joinable()) {
        try {
          CycleLocked();
        } catch (const std::exception& e) {
          LatchLocked("robot", e.what());
        }
      }
      if (fault_.active) {
        if (movej_status_ == MoveJStatus::kMoving) movej_status_ = MoveJStatus::kFailed;
        throw std::runtime_error("UR driver: movej stopped by a fault (" + fault_.source + "): " + fault_.message);
      }
      if (movej_status_ == MoveJStatus::kArrived) return;
      if (movej_status_ != MoveJStatus::kMoving) throw std::logic_error("UR driver: movej neither moving nor arrived");
    }
    // Paced by the background thread, or by Cycle's wait for a state package; without either,
    // one period of sleep keeps this from spinning.
    if (background_.joinable() || config_.state_wait <= 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(config_.control_period));
  }
}

void UrRobotDriver::Command(const plants::ArmVector& q, const plants::ArmVector& qd) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (fault_.active) return;  // no motion until Reset
  if (movej_status_ == MoveJStatus::kMoving) {
    LatchLocked("robot", "a streamed target arrived during a movej (wait for the movej to arrive)");
    return;
  }
  const double now = clock_();
  (void)qd;  // servoj takes positions only; the feed-forward is implied by the stream
  // Differences are over controller cycles, not the client's clock: the robot takes one
  // target per cycle whenever it arrived, so a client's scheduling jitter (a step 2.5 ms after
  // the last, the next 1.5 ms after) is no acceleration of the arm. The targets sent since the
  // last change are the cycles the robot had for it (at least one: this one), but at most two:
  // one late client step is jitter, while after a longer silence the robot has been holding and
  // takes the whole change in its next cycle (the command watchdog allows up to command_timeout
  // of silence, which must not widen what a step may change).
  const double dt =
      config_.control_period * static_cast<double>(std::clamp<std::int64_t>(sent_cycles_ - change_cycle_, 1, 2));
  if (!has_command_) {
    // The first target is checked against where the arm is.
    if (auto v = FindLimitViolation(config_.limits, q, state_.q, state_.qd, config_.control_period)) {
      LatchLocked("limits", "command refused: " + *v);
      return;
    }
    v_target_ = (q - state_.q) / config_.control_period;
    q_target_ = q;
    change_cycle_ = sent_cycles_;
    has_command_ = true;
  } else if (q != q_target_) {
    if (auto v = FindLimitViolation(config_.limits, q, q_target_, v_target_, dt)) {
      LatchLocked("limits", "command refused: " + *v);
      return;
    }
    v_target_ = (q - q_target_) / dt;
    q_target_ = q;
    change_cycle_ = sent_cycles_;
  } else if (sent_cycles_ > change_cycle_) {
    // The same target a cycle later: the reference is at rest. Without this, a move that starts
    // after a hold would be differenced over the whole hold, with the velocity from before it,
    // and its first (legal) acceleration step would look like a spike.
    v_target_.setZero();
    change_cycle_ = sent_cycles_;
  }
  last_command_time_ = now;
}

void UrRobotDriver::Cycle() {
  std::lock_guard<std::mutex> lock(mutex_);
  CycleLocked();
}

void UrRobotDriver::CycleLocked() {
  if (!rtde_) throw std::logic_error("UrRobotDriver: Cycle before Connect");
  if (fault_.active) return;  // the stop went out when the fault latched
  // A cycle that comes much less than a period after the previous one (a late thread catching
  // up) is not a controller cycle the robot could have filled: it does not count as a miss.
  const double started = clock_();
  const bool full_cycle = started - last_cycle_time_ >= 0.5 * config_.control_period;
  last_cycle_time_ = started;
  try {
    auto out = rtde_->ReceiveOutputs(config_.state_wait);
    if (out) {
      ParseStateLocked(*out);
      last_state_time_ = clock_();
      missed_cycles_ = 0;
    } else if (full_cycle) {
      ++missed_cycles_;
    }
  } catch (const std::exception& e) {
    LatchLocked("robot", e.what());
    return;
  }
  const double now = clock_();
  if (state_.safety_mode != 1 && state_.safety_mode != 2) {
    LatchLocked("robot", "safety mode " + std::to_string(state_.safety_mode) + " (" + SafetyModeName(state_.safety_mode) + ")");
    return;
  }
  // Counted cycles, and time in case this Cycle came late (half a period of slack for jitter).
  const double state_age = now - last_state_time_;
  if (missed_cycles_ >= config_.missed_state_cycles ||
      state_age > (config_.missed_state_cycles + 0.5) * config_.control_period) {
    std::ostringstream s;
    s << "no RTDE state package for " << missed_cycles_ << " cycles (" << state_age << " s; limit "
      << config_.missed_state_cycles << " cycles of " << config_.control_period << " s)";
    LatchLocked("watchdog", s.str());
    return;
  }
  if (movej_status_ == MoveJStatus::kMoving) {
    const bool there = (state_.q - movej_q_).cwiseAbs().maxCoeff() <= config_.movej_tolerance &&
                       state_.qd.cwiseAbs().maxCoeff() <= config_.movej_rest_speed;
    if (!there) {
      movej_rest_since_ = -1;
    } else if (movej_rest_since_ < 0) {
      movej_rest_since_ = now;
    } else if (now - movej_rest_since_ >= config_.movej_settle_time) {
      movej_status_ = MoveJStatus::kArrived;  // the program holds the arm at rest; nothing more to write
      return;
    }
    if (now > movej_deadline_) {
      std::ostringstream s;
      s << "movej did not arrive by its deadline (" << movej_deadline_ << " s; joint error "
        << (state_.q - movej_q_).cwiseAbs().maxCoeff() << " rad)";
      movej_status_ = MoveJStatus::kFailed;
      LatchLocked("watchdog", s.str());
      return;
    }
    sequence_ = sequence_ == 0x7FFFFFFF ? 1 : sequence_ + 1;
    try {
      SendRegistersLocked(movej_q_, sequence_, movej_id_, movej_v_, movej_a_);
      q_sent_ = movej_q_;
    } catch (const std::exception& e) {
      movej_status_ = MoveJStatus::kFailed;
      LatchLocked("robot", e.what());
    }
    return;
  }
  if (!has_command_) return;  // the program waits for the first target
  if (now - last_command_time_ > config_.command_timeout) {
    std::ostringstream s;
    s << "no new command from the diagram for " << now - last_command_time_ << " s (timeout " << config_.command_timeout
      << " s)";
    LatchLocked("watchdog", s.str());
    return;
  }
  // Wraps far beyond any run; stays positive (negative means stop).
  sequence_ = sequence_ == 0x7FFFFFFF ? 1 : sequence_ + 1;
  try {
    SendRegistersLocked(q_target_, sequence_, 0, 0.0, 0.0);
    q_sent_ = q_target_;
    ++sent_cycles_;
  } catch (const std::exception& e) {
    LatchLocked("robot", e.what());
  }
}

void UrRobotDriver::LatchLocked(const std::string& source, const std::string& message) {
  if (fault_.active) return;  // the first cause is the one that matters
  fault_.active = true;
  fault_.source = source;
  fault_.message = message;
  fault_.time = clock_();
  if (movej_status_ == MoveJStatus::kMoving) movej_status_ = MoveJStatus::kFailed;
  SendStopLocked();
}

void UrRobotDriver::SendStopLocked() {
  // Both paths, so one broken link does not keep the arm moving.
  std::string failures;
  if (rtde_ && rtde_->is_open()) {
    try {
      SendRegistersLocked(q_sent_, -1, 0, 0.0, 0.0);
    } catch (const std::exception& e) {
      failures += std::string("; stop register not sent: ") + e.what();
    }
  }
  try {
    script_->SendScript(GenerateStopScript(config_.script.stop_deceleration));
  } catch (const std::exception& e) {
    failures += std::string("; stopj program not sent: ") + e.what();
  }
  fault_.message += failures;
  if (stops_sent_++ == 0) first_stop_time_ = clock_();
}

void UrRobotDriver::Fault(const std::string& source, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  LatchLocked(source, message);
}

void UrRobotDriver::Reset() {
  bool reconnect;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reconnect = !rtde_ || !rtde_->is_open();
    fault_ = HardwareFault{};
    has_command_ = false;
    if (movej_status_ == MoveJStatus::kMoving) movej_status_ = MoveJStatus::kFailed;
    missed_cycles_ = 0;
    last_state_time_ = clock_();
    if (!reconnect) {
      // The stop program replaced the servo program: send it again.
      script_->SendScript(GenerateServoScript(config_.script));
      return;
    }
  }
  Connect();
}

RobotState UrRobotDriver::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}
HardwareFault UrRobotDriver::fault() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return fault_;
}
int UrRobotDriver::stops_sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stops_sent_;
}
double UrRobotDriver::first_stop_time() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return first_stop_time_;
}
std::int32_t UrRobotDriver::sequence() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sequence_;
}

void UrRobotDriver::RunInBackground() {
  if (background_.joinable()) return;
  background_stop_ = false;
  background_ = std::thread([this] {
    auto next = std::chrono::steady_clock::now();
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(config_.control_period));
    while (!background_stop_) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        try {
          CycleLocked();
        } catch (const std::exception& e) {
          LatchLocked("robot", e.what());
        }
      }
      // Late (a loaded machine): skip the lost cycles instead of running them back to back.
      next = std::max(next + period, std::chrono::steady_clock::now());
      std::this_thread::sleep_until(next);
    }
  });
}

void UrRobotDriver::StopBackground() {
  background_stop_ = true;
  if (background_.joinable()) background_.join();
}

}  // namespace tracepick::hardware
