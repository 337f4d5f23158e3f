#include "tracepick/diagrams/pick_setup.h"

#include <cmath>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "tracepick/common/frames.h"
#include "tracepick/perception/fcn/fcn_precision.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::diagrams {

motion::CollisionChecker MakeCellChecker(const motion::RobotModel& model, const bullet::CellConfig& cell,
                                         double padding) {
  motion::CollisionChecker checker(model);
  const Eigen::Vector3d& t = cell.table.size;
  checker.AddEnvironmentObject(
      "table", motion::Geometry::Box(t.x(), t.y(), t.z()),
      Eigen::Isometry3d(Eigen::Translation3d(cell.table.centre_xy.x(), cell.table.centre_xy.y(), -t.z() / 2)));
  checker.AllowCollision("base_link", "table");
  const Eigen::Vector3d inner = cell.bin.inner_size - Eigen::Vector3d(2 * padding, 2 * padding, -padding);
  checker.AddBin("bin", cell.bin.X_RB, inner, cell.bin.wall_thickness + 2 * padding);
  return checker;
}

std::string ResolveModelPath(const std::string& path) {
  if (path.empty()) return "";
  if (std::filesystem::path(path).is_absolute() || std::filesystem::exists(path)) return path;
  return motion::FindModelFile(path);
}

PickDiagramSetup MakePickDiagramSetup(const PickSimulationConfig& config, const motion::RobotModel& model,
                                      const bullet::CellConfig& cell, const parts::PartCatalogue& catalogue,
                                      const std::string& joint_limits, const motion::Vector6d& q_seed,
                                      double control_period, motion::Vector6d* place_q) {
  pick::PickMotionPlannerOptions motion_options;
  motion_options.limits = motion::JointLimits::Named(joint_limits);
  const auto motion = pick::PickMotionPlanner::WithCups(
      model, [&](const motion::RobotModel& m) { return MakeCellChecker(m, cell, config.obstacle_padding); },
      motion_options);
  const Eigen::Vector3d rim = cell.bin.X_RB * Eigen::Vector3d(0.0, 0.0, cell.bin.inner_size.z());
  const pick::FrameIk ready =
      motion->Solve("tcp_c", LookingDown(rim + Eigen::Vector3d(0.0, 0.0, config.sequencer.view_height)), q_seed, true);
  if (!ready.ok) throw std::runtime_error("the ready pose above the bin is unreachable: " + ready.reason);
  const pick::FrameIk place = motion->Solve("tcp_s", LookingDown(config.sequencer.place_point_R), ready.q, true);
  if (!place.ok) throw std::runtime_error("the place point is unreachable: " + place.reason);
  if (place_q) *place_q = place.q;

  PickDiagramSetup setup;
  setup.motion = motion;
  setup.planner = config.planner;
  setup.planner.pad_pressure_difference = cell.gripper.max_pressure_difference;
  if (std::isnan(setup.planner.floor_z)) setup.planner.floor_z = (cell.bin.X_RB * Eigen::Vector3d::Zero()).z();
  setup.sequencer = config.sequencer;
  setup.sequencer.period = control_period;
  setup.sequencer.ready_q = ready.q;
  double largest = 0.0, heaviest = 0.0;
  for (const std::string& name : catalogue.names()) {
    largest = std::max(largest, catalogue.Get(name).visual_mesh.Bounds().sizes().maxCoeff());
    heaviest = std::max(heaviest, catalogue.Get(name).mass);
  }
  if (std::isnan(setup.planner.min_pad_holding_force)) {
    setup.planner.min_pad_holding_force = heaviest * cell.gravity.norm() * PickSimulationConfig::kPadForceSafety;
  }
  setup.sequencer.min_lift_z = std::max(setup.sequencer.min_lift_z, rim.z() + largest + 0.02);
  // A held part lay at or above the floor: risen by the bin's depth (+ 2 cm) it is out of the bin.
  if (setup.sequencer.touch_ahead_rise == 0.0) setup.sequencer.touch_ahead_rise = cell.bin.inner_size.z() + 0.02;
  return setup;
}

std::shared_ptr<const perception::FcnPredictor> MakeFcnPredictor(const PickSimulationConfig& config,
                                                                 const PickDiagramSetup& setup) {
  if (config.policy != ProposerPolicy::kFcn) return nullptr;
  // Peaks only where the planner would take them: within its max_roi_distance of the touched
  // point, in pixels at the view height (the crop is at the camera's full resolution).
  perception::FcnPredictorConfig fcn;
  fcn.max_peak_distance_px = setup.planner.max_roi_distance * setup.intrinsics.fx() / config.sequencer.view_height;
  fcn.precision = perception::ParseFcnPrecision(config.model_precision);
  fcn.parallel_networks = config.parallel_networks;
  return std::make_shared<const perception::FcnPredictor>(perception::FcnPredictor::FromFiles(
      ResolveModelPath(config.suction_model), ResolveModelPath(config.grasp_model), fcn));
}

}  // namespace tracepick::diagrams
