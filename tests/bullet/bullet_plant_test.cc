#include "tracepick/plants/bullet/bullet_plant.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "test_parts.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::bullet {
namespace {

using plants::ArmVector;
using systems::testing::PortHarness;
namespace names = plants::port_names;

Scene OneBoxScene() {
  Scene scene;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.75, 0.0, 0.01 + 0.02);  // on the bin floor
  scene.parts.push_back(PartInstance{1, testing::MakeBoxPart({0.08, 0.06, 0.04}, 0.3), X});
  return scene;
}

SimCameraOptions SmallCamera() {
  SimCameraOptions camera;
  camera.intrinsics = perception::CameraIntrinsics::FromHorizontalFov(160, 120, 1.2);
  camera.noise.enabled = false;
  return camera;
}

TEST(BulletPlantTest, HasThePlantPortContract) {
  const BulletPlant plant({}, OneBoxScene(), SmallCamera());
  for (const char* input : {names::kJointPositionCommand, names::kJointVelocityCommand, names::kGripperCommand}) {
    EXPECT_NO_THROW(plant.GetInputPort(input)) << input;
  }
  for (const char* output : {names::kJointPosition, names::kJointVelocity, names::kGripperState, names::kXRTcp, names::kXRTcpS,
                             names::kXRTcpC, names::kCameraFrame, names::kGeometryPoses, names::kCheatPartPoses}) {
    EXPECT_NO_THROW(plant.GetOutputPort(output)) << output;
  }
  EXPECT_EQ(plant.num_input_ports(), 3);
  EXPECT_EQ(plant.num_output_ports(), 9);
  // No direct feedthrough: every output is a function of the state.
  for (int i = 0; i < plant.num_input_ports(); ++i) {
    for (int o = 0; o < plant.num_output_ports(); ++o) EXPECT_FALSE(plant.HasDirectFeedthrough(i, o));
  }
  PortHarness h(plant);
  EXPECT_EQ(h.EvalVector(names::kJointPosition).size(), 6);
  EXPECT_TRUE(h.EvalVector(names::kJointPosition).isApprox(Eigen::VectorXd(plant.config().initial_q)));
  EXPECT_NO_THROW(h.Eval<plants::GripperState>(names::kGripperState));
  EXPECT_NO_THROW(h.Eval<Eigen::Isometry3d>(names::kXRTcp));
  const auto& poses = h.Eval<plants::PartPoses>(names::kCheatPartPoses);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].id, 1);
  EXPECT_EQ(poses[0].type, "box");
  const auto& geometry = h.Eval<plants::GeometryPoses>(names::kGeometryPoses);
  EXPECT_EQ(geometry.back().name, "part_1");
  EXPECT_THROW(h.EvalVector(names::kGripperCommand), std::logic_error);  // an input, not an output
}

TEST(BulletPlantTest, StepsTowardsTheCommandAndFailsOnNaNNamingTheJoint) {
  const BulletPlant plant({}, OneBoxScene(), SmallCamera());
  PortHarness h(plant);
  ArmVector q = plant.config().initial_q;
  q[0] += 0.1;
  h.Fix(names::kJointPositionCommand, Eigen::VectorXd(q)).Fix(names::kGripperCommand, plants::GripperCommand{});
  for (int i = 0; i < 250; ++i) ASSERT_TRUE(h.DiscreteUpdate().succeeded());  // 0.5 s
  EXPECT_NEAR(h.EvalVector(names::kJointPosition)[0], q[0], 1e-4);
  EXPECT_NEAR(h.context().get_discrete_state(0)[0], 0.5, 1e-9);  // the world's clock

  const Eigen::VectorXd before = h.context().get_discrete_state(0);
  q[2] = std::numeric_limits<double>::quiet_NaN();
  h.Fix(names::kJointPositionCommand, Eigen::VectorXd(q));
  const systems::EventStatus status = h.DiscreteUpdate();
  EXPECT_TRUE(status.failed());
  EXPECT_NE(status.message().find("'elbow_joint') is nan"), std::string::npos) << status.message();
  EXPECT_EQ(std::memcmp(before.data(), h.context().get_discrete_state(0).data(), sizeof(double) * before.size()), 0);

  plants::GripperCommand bad;
  bad.force_n = 50;
  q[2] = plant.config().initial_q[2];
  h.Fix(names::kJointPositionCommand, Eigen::VectorXd(q)).Fix(names::kGripperCommand, bad);
  const systems::EventStatus gripper_status = h.DiscreteUpdate();
  EXPECT_TRUE(gripper_status.failed());
  EXPECT_NE(gripper_status.message().find("force_n = 50"), std::string::npos) << gripper_status.message();
}

// Runs `steps` updates on a fresh context and returns the final state.
Eigen::VectorXd RunPlant(const BulletPlant& plant, int steps) {
  PortHarness h(plant);
  ArmVector q = plant.config().initial_q;
  q[1] += 0.2;
  h.Fix(names::kJointPositionCommand, Eigen::VectorXd(q)).Fix(names::kGripperCommand, plants::GripperCommand{});
  for (int i = 0; i < steps; ++i) h.DiscreteUpdate();
  return h.context().get_discrete_state(0);
}

TEST(BulletPlantTest, ContextsAreIndependentAndBitIdenticalOnAnyThread) {
  const BulletPlant plant({}, OneBoxScene(), SmallCamera());
  const Eigen::VectorXd a = RunPlant(plant, 100);
  Eigen::VectorXd b;
  std::thread other([&] { b = RunPlant(plant, 100); });
  other.join();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
  EXPECT_GT((a - plant.initial_state()).norm(), 0.01);
}

TEST(BulletPlantTest, TheCameraSeesTheBinFromTcpC) {
  const BulletPlant plant({}, OneBoxScene(), SmallCamera());
  PortHarness h(plant);
  const auto& frame = h.Eval<plants::CameraFrame>(names::kCameraFrame);
  EXPECT_EQ(frame.depth.width(), 160);
  EXPECT_EQ(frame.depth.height(), 120);
  EXPECT_TRUE(frame.X_RC.isApprox(h.Eval<Eigen::Isometry3d>(names::kXRTcpC)));
  ASSERT_TRUE(frame.cheat_part_ids.has_value());
  ASSERT_TRUE(frame.color.has_value());
  int valid = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) valid += frame.depth.at(u, v) > 0.0f;
  }
  EXPECT_GT(valid, 160 * 120 / 2);  // the home pose looks down at the table and bin
}

}  // namespace
}  // namespace tracepick::bullet
