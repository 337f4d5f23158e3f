#pragma once

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/systems/faults/camera_fault_injector.h"
#include "tracepick/systems/framework/diagram.h"
#include "tracepick/systems/motion/trajectory/kinematic_limits.h"
#include "tracepick/systems/pick/grasp_planner.h"
#include "tracepick/systems/pick/pick_motion_planner.h"
#include "tracepick/systems/pick/pick_sequencer.h"

namespace tracepick::diagrams {

/// What the pick diagram needs besides its three swappable parts (plant, pen source, proposer).
struct PickDiagramSetup {
  std::shared_ptr<const pick::PickMotionPlanner> motion;  ///< shared by every diagram / trial
  pick::GraspPlannerConfig planner;
  pick::PickSequencerConfig sequencer;
  Eigen::Isometry3d X_RP{Eigen::Isometry3d::Identity()};  ///< pen tracker calibration (tracker in R)
  perception::CameraIntrinsics intrinsics{perception::CameraIntrinsics::RealSenseD435iDepth640x480()};
  motion::Vector6d q_initial{motion::Vector6d::Zero()};   ///< the plant's arm at the start
  faults::CameraFaultConfig camera_faults;
  double pen_dropout_probability{0.0};
};

/// The built pick diagram and the blocks a harness reads after a run (owned by `diagram`).
struct PickDiagram {
  std::unique_ptr<systems::Diagram> diagram;
  const systems::System* plant{nullptr};
  const systems::System* pen_source{nullptr};
  const systems::System* proposer{nullptr};
  const pick::PickSequencer* sequencer{nullptr};
};

/// The thesis's pick pipeline (fig. 4.5/4.6) as one diagram:
///
///   pen source ─touch─▶ [pen faults] ─▶ sequencer ─touch_pose─▶ ROI projector ─roi_center─▶ proposer
///   plant ─camera_frame─▶ [camera faults] ─▶ splitter ─depth, intrinsics─▶ proposer ─top_k─▶ grasp planner
///   grasp planner ─plans─▶ sequencer ─motion_request─▶ trajectory ─q_ref, v_ref─▶ plant
///   sequencer ─gripper_command─▶ plant ─joint_position, gripper_state─▶ sequencer
///
/// Any plant with the plant port contract (plants/plant_ports.h), any pen source with the pen
/// ports (tracepen/pen_types.h: X_PT, touch, tracking_valid) and any proposer with the proposer
/// ports (perception/grasp_candidates.h) fit. Sim-only wiring is by name: a pen source with a
/// cheat_part_poses input (the simulated operator) is fed from the plant's ground truth.
/// Throws what DiagramBuilder throws for a block without the expected ports (naming it).
PickDiagram BuildPickDiagram(const PickDiagramSetup& setup, std::unique_ptr<systems::System> plant,
                             std::unique_ptr<systems::System> pen_source,
                             std::unique_ptr<systems::System> proposer);

}  // namespace tracepick::diagrams
