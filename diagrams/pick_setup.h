#pragma once

#include <memory>
#include <string>

#include "tracepick/diagrams/pick_diagram.h"
#include "tracepick/diagrams/pick_simulation_config.h"
#include "tracepick/perception/fcn/fcn_predictor.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::diagrams {

/// The cell's static obstacles for the motion planner: the table and the bin of `cell`, the bin's
/// walls `padding` (m) thicker on both sides and taller (the floor's top stays where it is).
motion::CollisionChecker MakeCellChecker(const motion::RobotModel& model, const bullet::CellConfig& cell,
                                         double padding);

/// A model file as given (absolute, or relative to the working folder), or else under the models
/// folder (motion::FindModelFile); "" stays "".
std::string ResolveModelPath(const std::string& path);

/// What a PickDiagramSetup takes from the pick config and the cell, for any plant (the Bullet cell
/// of PickSimulation, a real one of `tracepick run`): the motion planner (cell obstacles, the
/// named joint limits), the grasp planner and sequencer configs with the cell's vacuum and control
/// period, the ready pose (the camera view_height above the bin's rim centre, IK seeded by
/// q_seed), and the lift height clearing the rim with the largest catalogue part below the pad.
/// Pen calibration, intrinsics, faults and q_initial are the caller's. Throws std::runtime_error
/// when the ready or the place pose is unreachable; *place_q (optional) gets the place pose's IK.
PickDiagramSetup MakePickDiagramSetup(const PickSimulationConfig& config, const motion::RobotModel& model,
                                      const bullet::CellConfig& cell, const parts::PartCatalogue& catalogue,
                                      const std::string& joint_limits, const motion::Vector6d& q_seed,
                                      double control_period, motion::Vector6d* place_q = nullptr);

/// The FCN predictor of config's models for the fcn policy (null for the others), its candidates
/// limited to the planner's max_roi_distance around the touched point at the view height.
std::shared_ptr<const perception::FcnPredictor> MakeFcnPredictor(const PickSimulationConfig& config,
                                                                 const PickDiagramSetup& setup);

}  // namespace tracepick::diagrams
