#include "tracepick/systems/pick/numeric_ik_block.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::pick {
namespace {

using systems::testing::PortHarness;

// A non-UR arm: a vertical linear axis carrying a 3-link planar arm with a wrist roll, five joints.
constexpr const char* kGantryArm = R"(<?xml version="1.0"?>
<robot name="gantry_arm">
  <link name="base"/>
  <link name="carriage"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tool"/>
  <joint name="lift" type="prismatic"><parent link="base"/><child link="carriage"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.5" velocity="0.5" effort="100"/></joint>
  <joint name="j1" type="revolute"><parent link="carriage"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" velocity="2" effort="50"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" velocity="2" effort="50"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" velocity="2" effort="50"/></joint>
  <joint name="roll" type="revolute"><parent link="l3"/><child link="tool"/><origin xyz="0.1 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="3" effort="10"/></joint>
</robot>)";

motion::KinematicChain Chain() {
  static const motion::RobotModel model = motion::RobotModel::FromUrdfString(kGantryArm, "gantry_arm");
  return motion::KinematicChain(model, "base", "tool");
}

TEST(NumericIkBlockTest, SolvesAnyChainAtItsPorts) {
  const motion::KinematicChain chain = Chain();
  NumericIkBlock block{motion::NumericIkSolver(chain)};
  EXPECT_EQ(block.num_joints(), 5);
  PortHarness h(block);
  Eigen::VectorXd q_true(5);
  q_true << 0.2, 0.5, -0.7, 0.4, 1.0;
  const Eigen::Isometry3d target = chain.CalcPose(q_true);
  h.Fix("X_RF", target).Fix("q_seed", Eigen::VectorXd(Eigen::VectorXd::Zero(5)));
  const auto& answer = h.Eval<motion::NumericIkResult>("answer");
  ASSERT_TRUE(answer.ok()) << answer.reason;
  const Eigen::VectorXd q = h.EvalVector("q");
  EXPECT_EQ(q, answer.q);
  const Eigen::Isometry3d reached = chain.CalcPose(q);
  EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6);
  EXPECT_TRUE(reached.linear().isApprox(target.linear(), 1e-5));
}

TEST(NumericIkBlockTest, UnreachableAndNanTargetsHoldTheSeedNeverNan) {
  NumericIkBlock block{motion::NumericIkSolver(Chain())};
  PortHarness h(block);
  Eigen::VectorXd seed(5);
  seed << 0.1, 0.2, 0.3, 0.4, 0.5;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.2);  // beyond the 0.8 m reach
  h.Fix("X_RF", far).Fix("q_seed", seed);
  EXPECT_FALSE(h.Eval<motion::NumericIkResult>("answer").ok());
  EXPECT_FALSE(h.Eval<motion::NumericIkResult>("answer").reason.empty());
  EXPECT_EQ(h.EvalVector("q"), seed);

  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  h.Fix("X_RF", nan);
  EXPECT_EQ(h.Eval<motion::NumericIkResult>("answer").status, motion::IkStatus::kInvalidTarget);
  EXPECT_TRUE(h.EvalVector("q").allFinite());
  h.Fix("q_seed", Eigen::VectorXd(Eigen::VectorXd::Constant(5, std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(h.EvalVector("q").allFinite());
}

TEST(NumericIkBlockTest, AFilterRefusalIsAStatusAndTheSeedIsHeld) {
  const motion::KinematicChain chain = Chain();
  int calls = 0;
  NumericIkBlock block(motion::NumericIkSolver(chain), [&calls](const Eigen::VectorXd&) {
    ++calls;
    return false;
  });
  PortHarness h(block);
  Eigen::VectorXd q_true(5);
  q_true << 0.2, 0.5, -0.7, 0.4, 1.0;
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(5);
  h.Fix("X_RF", chain.CalcPose(q_true)).Fix("q_seed", seed);
  const auto& answer = h.Eval<motion::NumericIkResult>("answer");
  EXPECT_EQ(answer.status, motion::IkStatus::kRejected);
  EXPECT_NE(answer.reason.find("validity filter"), std::string::npos);
  EXPECT_EQ(h.EvalVector("q"), seed);
  (void)h.EvalVector("q");
  EXPECT_EQ(calls, 1);  // cached: one solve per input change
  EXPECT_STREQ(motion::to_string(motion::IkStatus::kRejected), "rejected");
}

}  // namespace
}  // namespace tracepick::pick
