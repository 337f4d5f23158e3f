#include "tracepick/plants/hardware/hardware_plant.h"

#include <stdexcept>

#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::hardware {

using systems::Context;
using systems::EventStatus;
namespace names = plants::port_names;

HardwarePlant::HardwarePlant(HardwarePlantOptions options, std::shared_ptr<RobotInterface> robot,
                             std::shared_ptr<GripperInterface> gripper, std::shared_ptr<DepthCameraInterface> camera)
    : options_(std::move(options)), robot_(std::move(robot)), gripper_(std::move(gripper)), camera_(std::move(camera)) {
  if (!robot_) throw std::invalid_argument("HardwarePlant: no robot driver given");
  if (!(options_.control_period > 0))
    throw std::invalid_argument("HardwarePlant: control_period " + std::to_string(options_.control_period) + " must be > 0");
  if (options_.urdf_path.empty()) options_.urdf_path = motion::FindModelFile("ur10/ur10.urdf");
  model_ = std::make_unique<motion::RobotModel>(motion::RobotModel::FromUrdfFile(options_.urdf_path));
  chain_tcp_ = std::make_unique<motion::KinematicChain>(*model_, options_.root_link, "tcp");
  chain_tcp_s_ = std::make_unique<motion::KinematicChain>(*model_, options_.root_link, "tcp_s");
  chain_tcp_c_ = std::make_unique<motion::KinematicChain>(*model_, options_.root_link, "tcp_c");
  for (const auto* c : {chain_tcp_.get(), chain_tcp_s_.get(), chain_tcp_c_.get()})
    if (c->num_joints() != plants::kArmJointCount)
      throw std::invalid_argument("HardwarePlant: " + options_.urdf_path + ": chain " + options_.root_link + " -> " +
                                  c->tip() + " has " + std::to_string(c->num_joints()) + " joints, expected 6");

  q_cmd_port_ = DeclareVectorInputPort(names::kJointPositionCommand, plants::kArmJointCount).get_index();
  v_cmd_port_ = DeclareVectorInputPort(names::kJointVelocityCommand, plants::kArmJointCount, systems::InputPortOptions{false})
                    .get_index();
  gripper_cmd_port_ = DeclareAbstractInputPort<plants::GripperCommand>(names::kGripperCommand).get_index();
  // Where the arm is now, not q = 0: a planner reading joint_position at t0 must not plan from
  // a pose the arm is not in.
  HardwareMeasurement initial;
  const RobotState rs = robot_->state();
  initial.q = rs.q;
  initial.qd = rs.qd;
  initial.fault = robot_->fault();
  measurement_ = DeclareAbstractState(initial);
  DeclarePeriodicUnrestrictedUpdateEvent(options_.control_period, 0.0, &HardwarePlant::Update);

  const std::vector<systems::DependencyTicket> state_only{abstract_state_ticket()};
  DeclareVectorOutputPort(
      names::kJointPosition, plants::kArmJointCount,
      [this](const Context& c, Eigen::VectorXd* y) { *y = M(c).q; }, state_only);
  DeclareVectorOutputPort(
      names::kJointVelocity, plants::kArmJointCount,
      [this](const Context& c, Eigen::VectorXd* y) { *y = M(c).qd; }, state_only);
  DeclareAbstractOutputPort<plants::GripperState>(
      names::kGripperState, plants::GripperState{},
      [this](const Context& c, plants::GripperState* y) { *y = M(c).gripper; }, state_only);
  const std::pair<const char*, const motion::KinematicChain*> frames[] = {
      {names::kXRTcp, chain_tcp_.get()}, {names::kXRTcpS, chain_tcp_s_.get()}, {names::kXRTcpC, chain_tcp_c_.get()}};
  for (const auto& [name, chain] : frames) {
    const motion::KinematicChain* ch = chain;
    DeclareAbstractOutputPort<Eigen::Isometry3d>(
        name, Eigen::Isometry3d::Identity(),
        [this, ch](const Context& c, Eigen::Isometry3d* y) { *y = Fk(*ch, M(c).q); }, state_only);
  }
  DeclareAbstractOutputPort<plants::CameraFrame>(
      names::kCameraFrame, plants::CameraFrame{},
      [this](const Context& c, plants::CameraFrame* y) { *y = M(c).camera; }, state_only);
  DeclareAbstractOutputPort<HardwareFault>(
      "fault", HardwareFault{}, [this](const Context& c, HardwareFault* y) { *y = M(c).fault; }, state_only);
}

HardwarePlant::~HardwarePlant() = default;

const HardwareMeasurement& HardwarePlant::M(const Context& context) const {
  return context.get_abstract_state<HardwareMeasurement>(measurement_);
}

Eigen::Isometry3d HardwarePlant::Fk(const motion::KinematicChain& chain, const plants::ArmVector& q) const {
  return chain.CalcPose(q);
}

EventStatus HardwarePlant::Update(const Context& context, systems::State* state) const {
  HardwareMeasurement& m = state->get_mutable_abstract_value<HardwareMeasurement>(measurement_);
  const plants::ArmVector q_cmd = get_input_port(q_cmd_port_).Eval(context);
  const plants::ArmVector v_cmd = get_input_port(v_cmd_port_).HasValue(context)
                                      ? plants::ArmVector(get_input_port(v_cmd_port_).Eval(context))
                                      : plants::ArmVector::Zero();
  robot_->Command(q_cmd, v_cmd);
  if (!options_.robot_cycles_itself) robot_->Cycle();
  const RobotState rs = robot_->state();
  m.q = rs.q;
  m.qd = rs.qd;
  if (gripper_) {
    try {
      // A fault also holds the gripper: no new goal while faulted.
      if (!robot_->fault().active) gripper_->Command(get_input_port(gripper_cmd_port_).Eval<plants::GripperCommand>(context));
      m.gripper = gripper_->Poll();
    } catch (const std::exception& e) {
      robot_->Fault("gripper", e.what());
    }
  }
  if (camera_ && context.get_time() - m.last_capture_time >= options_.camera_period - 1e-12) {
    try {
      DepthCapture c = camera_->Capture();
      m.camera.depth = std::move(c.depth);
      m.camera.intrinsics = c.intrinsics;
      m.camera.X_RC = c.X_RC ? *c.X_RC : Fk(*chain_tcp_c_, m.q);
      m.camera.color = std::move(c.color);
      m.camera.timestamp = context.get_time();
      m.has_camera_frame = true;
      m.last_capture_time = context.get_time();
    } catch (const std::exception& e) {
      robot_->Fault("camera", e.what());
    }
  }
  m.fault = robot_->fault();
  return EventStatus::Succeeded();
}

void HardwarePlant::ReadRobotState(Context* context) const {
  HardwareMeasurement& m = context->get_mutable_abstract_state<HardwareMeasurement>(measurement_);
  const RobotState rs = robot_->state();
  m.q = rs.q;
  m.qd = rs.qd;
  m.fault = robot_->fault();
}

void HardwarePlant::ResetFault(Context* context) const {
  robot_->Reset();
  context->get_mutable_abstract_state<HardwareMeasurement>(measurement_).fault = robot_->fault();
}

}  // namespace tracepick::hardware
