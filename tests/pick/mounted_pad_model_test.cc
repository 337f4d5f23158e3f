#include "tracepick/systems/pick/mounted_pad_model.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::pick {
namespace {

motion::RobotModel Ur10() { return motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf")); }

std::vector<std::string> ShapeNames(const motion::RobotModel& model, const std::string& link) {
  std::vector<std::string> names;
  for (const motion::Shape& shape : model.GetLink(link).collisions) names.push_back(shape.name);
  return names;
}

TEST(MountedPadModelTest, KeepsOnlyTheMountedCupOfTheGripper) {
  const motion::RobotModel model = Ur10();
  EXPECT_EQ(ShapeNames(model, "vacuum_pad_link"),
            (std::vector<std::string>{"tube", "pad_L", "pad_M", "pad_M_fitting", "pad_S", "pad_S_fitting"}));
  const motion::RobotModel medium = MountedPadModel(model, plants::PadSize::kMedium);
  EXPECT_EQ(ShapeNames(medium, "vacuum_pad_link"), (std::vector<std::string>{"tube", "pad_M", "pad_M_fitting"}));
  EXPECT_EQ(ShapeNames(MountedPadModel(model, plants::PadSize::kLarge), "vacuum_pad_link"),
            (std::vector<std::string>{"tube", "pad_L"}));
  // Every other link as it was.
  EXPECT_EQ(ShapeNames(medium, "gripper_body"), ShapeNames(model, "gripper_body"));
  EXPECT_EQ(ShapeNames(medium, "finger_left_link"), ShapeNames(model, "finger_left_link"));
  EXPECT_EQ(medium.num_links(), model.num_links());
  EXPECT_EQ(medium.num_joints(), model.num_joints());
}

}  // namespace
}  // namespace tracepick::pick
