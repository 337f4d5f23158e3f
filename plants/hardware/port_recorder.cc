#include "tracepick/plants/hardware/port_recorder.h"

#include <nlohmann/json.hpp>

#include "tracepick/plants/hardware/port_log_json_impl.h"

#include <Eigen/Geometry>

#include "tracepick/plants/hardware/hardware_fault.h"
#include "tracepick/plants/hardware/port_log.h"
#include "tracepick/plants/plant_ports.h"

namespace tracepick::hardware {

namespace names = plants::port_names;

PortRecorder::PortRecorder(const std::string& path, double period, bool append) : path_(path) {
  if (!(period > 0)) throw std::invalid_argument("PortRecorder: period " + std::to_string(period) + " must be > 0");
  out_ = std::make_unique<std::ofstream>(path, append ? std::ios::app : std::ios::trunc);
  if (!*out_) throw std::runtime_error("PortRecorder: cannot open '" + path + "' for writing");
  DeclareVectorInputPort(names::kJointPosition, plants::kArmJointCount);
  DeclareVectorInputPort(names::kJointVelocity, plants::kArmJointCount);
  DeclareAbstractInputPort<Eigen::Isometry3d>(names::kXRTcp, Eigen::Isometry3d::Identity());
  DeclareAbstractInputPort<plants::GripperState>(names::kGripperState);
  DeclareAbstractInputPort<HardwareFault>("fault");
  DeclareVectorInputPort(names::kJointPositionCommand, plants::kArmJointCount, systems::InputPortOptions{false});
  DeclareAbstractInputPort<plants::GripperCommand>(names::kGripperCommand, plants::GripperCommand{},
                                                   systems::InputPortOptions{false});
  DeclarePeriodicPublishEvent(period, 0.0, &PortRecorder::Write);
}

systems::EventStatus PortRecorder::Write(const systems::Context& context) const {
  auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  const Eigen::Isometry3d& X = GetInputPort(names::kXRTcp).Eval<Eigen::Isometry3d>(context);
  const auto& g = GetInputPort(names::kGripperState).Eval<plants::GripperState>(context);
  const auto& f = GetInputPort("fault").Eval<HardwareFault>(context);
  nlohmann::json j;
  j["t"] = context.get_time();
  j[names::kJointPosition] = vec(GetInputPort(names::kJointPosition).Eval(context));
  j[names::kJointVelocity] = vec(GetInputPort(names::kJointVelocity).Eval(context));
  j[names::kXRTcp] = std::vector<double>(X.matrix().data(), X.matrix().data() + 16);
  j[names::kGripperState] = internal::GripperStateToJson(g);
  j["fault"] = {{"active", f.active}, {"source", f.source}, {"message", f.message}, {"time", f.time}};
  const auto& q_cmd = GetInputPort(names::kJointPositionCommand);
  if (q_cmd.HasValue(context)) j[names::kJointPositionCommand] = vec(q_cmd.Eval(context));
  const auto& g_cmd = GetInputPort(names::kGripperCommand);
  if (g_cmd.HasValue(context))
    j[names::kGripperCommand] = internal::GripperCommandToJson(g_cmd.Eval<plants::GripperCommand>(context));
  std::lock_guard<std::mutex> lock(mutex_);
  *out_ << j.dump() << '\n';
  if (!*out_) return systems::EventStatus::Failed("PortRecorder: writing '" + path_ + "' failed");
  return systems::EventStatus::Succeeded();
}

void PortRecorder::Flush() const {
  std::lock_guard<std::mutex> lock(mutex_);
  out_->flush();
}

}  // namespace tracepick::hardware
