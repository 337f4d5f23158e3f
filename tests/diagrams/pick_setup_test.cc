#include "tracepick/diagrams/pick_setup.h"

#include <gtest/gtest.h>

#include "tracepick/common/frames.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/pick/pick_motion_planner.h"

namespace tracepick::diagrams {
namespace {

const motion::RobotModel& Model() {
  static const motion::RobotModel model = motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"));
  return model;
}

motion::Vector6d Home() {
  motion::Vector6d q;
  q << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  return q;
}

// The pad (r 15 mm) 6 mm from the bin's inner +x wall, 10 cm above the floor: clear of the
// exact bin, inside the padded one.
TEST(PickSetupTest, ThePaddedCellKeepsTheToolFromTheBinWalls) {
  const bullet::CellConfig cell;
  const double wall_x = cell.bin.X_RB.translation().x() + 0.5 * cell.bin.inner_size.x();
  const double floor_z = cell.bin.X_RB.translation().z();
  pick::PickMotionPlanner exact(Model(), MakeCellChecker(Model(), cell, 0.0));
  const pick::FrameIk ik =
      exact.Solve("tcp_s", LookingDown(Eigen::Vector3d(wall_x - 0.021, 0.0, floor_z + 0.1)), Home(), true);
  ASSERT_TRUE(ik.ok) << ik.reason;
  motion::CollisionChecker padded = MakeCellChecker(Model(), cell, 0.01);
  Eigen::VectorXd q(7);
  q << ik.q, 0.02;
  EXPECT_TRUE(padded.IsInCollision(q));
  EXPECT_FALSE(MakeCellChecker(Model(), cell, 0.0).IsInCollision(q));
  // Padding does not raise the floor: the pad 2 mm above it, in the middle, is clear.
  const pick::FrameIk low = exact.Solve("tcp_s", LookingDown(cell.bin.X_RB * Eigen::Vector3d(0, 0, 0.002)), Home(), true);
  ASSERT_TRUE(low.ok) << low.reason;
  q << low.q, 0.0;
  EXPECT_FALSE(padded.IsInCollision(q));
}

TEST(PickSetupTest, TheSetupLooksAtTheBinAndLiftsOverItsRim) {
  PickSimulationConfig config;
  const bullet::CellConfig cell;
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  motion::Vector6d place_q;
  const PickDiagramSetup setup =
      MakePickDiagramSetup(config, Model(), cell, catalogue, "ur10_default", cell.initial_q, 0.002, &place_q);
  ASSERT_TRUE(setup.motion);
  EXPECT_EQ(setup.sequencer.period, 0.002);
  EXPECT_EQ(setup.planner.pad_pressure_difference, cell.gripper.max_pressure_difference);
  const Eigen::Vector3d rim = cell.bin.X_RB * Eigen::Vector3d(0, 0, cell.bin.inner_size.z());
  const Eigen::Isometry3d X_RC = setup.motion->CalcFramePose("tcp_c", setup.sequencer.ready_q);
  EXPECT_LT((X_RC.translation() - rim - Eigen::Vector3d(0, 0, config.sequencer.view_height)).norm(), 1e-6);
  EXPECT_LT((setup.motion->CalcFramePose("tcp_s", place_q).translation() - config.sequencer.place_point_R).norm(), 1e-6);
  // The baseplate (190 mm) is the largest part: the lift clears the rim with it hanging below.
  EXPECT_GE(setup.sequencer.min_lift_z, rim.z() + 0.19 + 0.02 - 1e-6);
  // It is also the heaviest (342 g): the weakest pad used carries 1.5 x its weight, so the 10 mm
  // pad (6.3 N) is used and the 6 mm one (2.3 N) is not; a number in the config is kept.
  EXPECT_NEAR(setup.planner.min_pad_holding_force, 0.342 * 9.81 * PickSimulationConfig::kPadForceSafety, 0.02);
  PickSimulationConfig fixed = config;
  fixed.planner.min_pad_holding_force = 1.0;
  EXPECT_EQ(MakePickDiagramSetup(fixed, Model(), cell, catalogue, "ur10_default", cell.initial_q, 0.002).planner.min_pad_holding_force,
            1.0);
  // An unreachable place point is an error naming it.
  config.sequencer.place_point_R = Eigen::Vector3d(3.0, 0.0, 0.5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      MakePickDiagramSetup(config, Model(), cell, catalogue, "ur10_default", cell.initial_q, 0.002),
      std::runtime_error, "place point is unreachable");
}

TEST(PickSetupTest, TheFcnPredictorLooksOnlyNearTheTouchedPoint) {
  PickSimulationConfig config;
  PickDiagramSetup setup;
  setup.planner.max_roi_distance = 0.03;
  const auto fcn = MakeFcnPredictor(config, setup);
  ASSERT_TRUE(fcn);
  EXPECT_NEAR(fcn->config().max_peak_distance_px, 0.03 * setup.intrinsics.fx() / config.sequencer.view_height, 1e-9);
  EXPECT_EQ(fcn->config().precision, perception::FcnPrecision::kFloat32);
  EXPECT_FALSE(fcn->config().parallel_networks);
  config.model_precision = "bf16";
  config.parallel_networks = true;
  const auto fast = MakeFcnPredictor(config, setup);
  EXPECT_EQ(fast->config().precision, perception::FcnPrecision::kBFloat16);
  EXPECT_TRUE(fast->config().parallel_networks);
  config.policy = ProposerPolicy::kPen;
  EXPECT_FALSE(MakeFcnPredictor(config, setup));
  EXPECT_EQ(ResolveModelPath(""), "");
}

}  // namespace
}  // namespace tracepick::diagrams
