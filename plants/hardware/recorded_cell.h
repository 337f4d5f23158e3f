#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "tracepick/plants/hardware/gripper_interface.h"
#include "tracepick/plants/hardware/port_log.h"
#include "tracepick/plants/hardware/robot_interface.h"

namespace tracepick::hardware {

/// Where a replayed diagram's commands left the recorded ones (RecordedCell).
struct ReplayDivergence {
  double tolerance{1e-9};           ///< rad: a joint command further than this from the log diverged
  bool commands_recorded{true};     ///< false: a format 1 log, nothing to compare
  std::int64_t compared{0};         ///< joint commands compared
  // The first joint divergence.
  bool joint_diverged{false};
  double joint_time{0.0};           ///< s, plant time of the recorded command
  int joint{-1};                    ///< the joint furthest off at that time
  double joint_recorded{0.0}, joint_replayed{0.0};  ///< rad
  double joint_magnitude{0.0};      ///< rad, |replayed - recorded| of that joint then
  double max_joint_magnitude{0.0};  ///< rad, over the whole replay
  std::int64_t joint_diverged_steps{0};
  // The first gripper goal divergence.
  bool gripper_diverged{false};
  double gripper_time{0.0};
  std::string gripper_field;        ///< the first field that differs (GripperCommand's name)
  std::string gripper_recorded, gripper_replayed;
  bool diverged() const { return joint_diverged || gripper_diverged; }
  /// {"diverged": ..., "compared_steps": ..., "joint": {...} | null, "gripper": {...} | null, ...}
  std::string ToJson() const;
};

/// A recorded hardware run (a PortRecorder log, port_log.h) as the robot and gripper drivers of
/// a HardwarePlant, so the same pick diagram runs offline on the recorded sensor data (camera:
/// the run's depth replay; pen: its pen replay). Lock-step: BeginStep(t) before each control
/// step that starts at plant time t (HardwareRunOptions::before_step).
///
/// Timing rule (zero-order hold on the log's lines, no interpolation): the recorder publishes
/// at the end of each step, so the plant update at time t measured what the log holds at
/// t + h: the update reads the first line with time >= t + h (the first of equal times: a new
/// cycle's initialization line repeats the time). The command the plant receives at t is the
/// one the recorder logged at t (the last line with time <= t); each Command is compared with
/// it and the differences are kept in divergence(). Past the log's end the last line holds.
/// The recorded fault latches as it did; Fault() (the run's end) latches locally.
class RecordedCell final : public RobotInterface, public GripperInterface {
 public:
  /// Throws std::invalid_argument for an empty log, a control_period <= 0 or a negative tolerance.
  RecordedCell(std::vector<PortLogLine> log, double control_period, double tolerance = 1e-9);

  void BeginStep(double t);
  double end_time() const { return log_.back().t; }
  std::size_t num_lines() const { return log_.size(); }
  ReplayDivergence divergence() const;

  // RobotInterface
  void Connect() override {}
  void Command(const plants::ArmVector& q, const plants::ArmVector& qd) override;
  void Cycle() override;
  RobotState state() const override;
  HardwareFault fault() const override;
  void Fault(const std::string& source, const std::string& message) override;
  void Reset() override;
  // GripperInterface
  void Command(const plants::GripperCommand& command) override;
  plants::GripperState Poll() override;

 private:
  std::size_t MeasurementIndex(double t) const;
  std::size_t ReferenceIndex(double t) const;

  std::vector<PortLogLine> log_;
  double h_;
  mutable std::mutex mutex_;
  double step_time_;
  std::size_t measured_ = 0;  // the line the arm / gripper / fault are read from
  HardwareFault local_fault_;
  ReplayDivergence divergence_;
};

}  // namespace tracepick::hardware
