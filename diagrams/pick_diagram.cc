#include "tracepick/diagrams/pick_diagram.h"

#include <utility>

#include "tracepick/plants/camera_frame_splitter.h"
#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/faults/pen_fault_injector.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/pick/trajectory_block.h"
#include "tracepick/systems/primitives/constant_value_source.h"
#include "tracepick/systems/tracepen/pen_roi_projector.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::diagrams {

namespace names = plants::port_names;
namespace pen = tracepen::pen_ports;

PickDiagram BuildPickDiagram(const PickDiagramSetup& setup, std::unique_ptr<systems::System> plant_system,
                             std::unique_ptr<systems::System> pen_system,
                             std::unique_ptr<systems::System> proposer_system) {
  systems::DiagramBuilder builder("pick");
  PickDiagram result;
  auto* plant = builder.AddNamedSystem("plant", std::move(plant_system));
  auto* pen_source = builder.AddNamedSystem("pen", std::move(pen_system));
  auto* proposer = builder.AddNamedSystem("proposer", std::move(proposer_system));

  // Faults sit between the sources and their consumers (pass-through when their rates are 0).
  auto* pen_faults = builder.AddNamedSystem<faults::PenFaultInjector>("pen_faults", setup.pen_dropout_probability);
  auto* camera_faults = builder.AddNamedSystem<faults::CameraFaultInjector>("camera_faults", setup.camera_faults);
  auto* splitter = builder.AddNamedSystem<plants::CameraFrameSplitter>("camera");
  auto* roi = builder.AddNamedSystem<tracepen::PenRoiProjector>("roi", setup.X_RP);
  auto* intrinsics =
      builder.AddNamedSystem<systems::ConstantValueSource<perception::CameraIntrinsics>>("intrinsics", setup.intrinsics);
  auto* planner = builder.AddNamedSystem<pick::GraspPlanner>("grasp_planner", setup.motion, setup.planner);
  auto* sequencer = builder.AddNamedSystem<pick::PickSequencer>("sequencer", setup.motion, setup.sequencer);
  const motion::JointLimits& limits = setup.motion->options().limits;
  auto* trajectory = builder.AddNamedSystem<pick::TrajectoryBlock>(
      "trajectory", motion::KinematicLimits(limits.velocity(), limits.acceleration()), setup.q_initial,
      setup.sequencer.period, limits.lower(), limits.upper());

  // Operator and pen.
  if (pen_source->HasInputPort(names::kCheatPartPoses)) {
    builder.Connect(plant->GetOutputPort(names::kCheatPartPoses), pen_source->GetInputPort(names::kCheatPartPoses));
  }
  if (pen_source->HasInputPort("touch_request")) {
    builder.Connect(sequencer->GetOutputPort("touch_request"), pen_source->GetInputPort("touch_request"));
  }
  builder.Connect(pen_source->GetOutputPort(pen::kTouch), pen_faults->GetInputPort(pen::kTouch));
  builder.Connect(pen_source->GetOutputPort(pen::kTrackingValid), pen_faults->GetInputPort(pen::kTrackingValid));
  builder.Connect(pen_faults->GetOutputPort(pen::kTouch), sequencer->GetInputPort("pen_touch"));
  builder.Connect(pen_faults->GetOutputPort(pen::kTrackingValid), sequencer->GetInputPort("pen_tracking"));
  // The latched touch, seen from the camera where it is now.
  builder.Connect(sequencer->GetOutputPort("touch_pose"), roi->GetInputPort(pen::kXPT));
  builder.Connect(plant->GetOutputPort(names::kXRTcpC), roi->GetInputPort("X_RC"));
  builder.Connect(intrinsics->get_output_port(0), roi->GetInputPort("intrinsics"));
  builder.Connect(roi->GetOutputPort("roi"), sequencer->GetInputPort("pen_roi"));

  // Camera -> proposer -> grasp planner -> sequencer.
  builder.Connect(plant->GetOutputPort(names::kCameraFrame), camera_faults->GetInputPort(names::kCameraFrame));
  builder.Connect(camera_faults->GetOutputPort(names::kCameraFrame), splitter->GetInputPort(names::kCameraFrame));
  builder.Connect(splitter->GetOutputPort("depth"), proposer->GetInputPort(perception::kProposerDepthPort));
  builder.Connect(splitter->GetOutputPort("intrinsics"), proposer->GetInputPort(perception::kProposerIntrinsicsPort));
  builder.Connect(roi->GetOutputPort("roi_center"), proposer->GetInputPort(perception::kProposerRoiCenterPort));
  builder.Connect(proposer->GetOutputPort(perception::kProposerTopKPort), planner->GetInputPort("candidates"));
  builder.Connect(camera_faults->GetOutputPort(names::kCameraFrame), planner->GetInputPort(names::kCameraFrame));
  builder.Connect(plant->GetOutputPort(names::kJointPosition), planner->GetInputPort("q"));
  builder.Connect(roi->GetOutputPort("roi_center"), planner->GetInputPort("roi_center"));
  builder.Connect(planner->GetOutputPort("plans"), sequencer->GetInputPort("grasp_plans"));

  // Sequencer <-> plant and trajectory.
  builder.Connect(plant->GetOutputPort(names::kJointPosition), sequencer->GetInputPort(names::kJointPosition));
  builder.Connect(plant->GetOutputPort(names::kGripperState), sequencer->GetInputPort(names::kGripperState));
  builder.Connect(sequencer->GetOutputPort("motion_request"), trajectory->GetInputPort("request"));
  builder.Connect(trajectory->GetOutputPort("status"), sequencer->GetInputPort("motion_status"));
  builder.Connect(trajectory->GetOutputPort("q_ref"), plant->GetInputPort(names::kJointPositionCommand));
  builder.Connect(trajectory->GetOutputPort("v_ref"), plant->GetInputPort(names::kJointVelocityCommand));
  builder.Connect(sequencer->GetOutputPort(names::kGripperCommand), plant->GetInputPort(names::kGripperCommand));

  builder.ExportOutput(sequencer->GetOutputPort("outcome"), "outcome");
  result.plant = plant;
  result.pen_source = pen_source;
  result.proposer = proposer;
  result.sequencer = sequencer;
  result.diagram = builder.Build();
  return result;
}

}  // namespace tracepick::diagrams
