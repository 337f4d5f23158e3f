// Every malformed or unsupported URDF fails with a std::runtime_error that names the file,
// the link or joint, and the problem.
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion {
namespace {

const char* const kLinks = R"(<link name="a"/><link name="b"/>)";

std::string Robot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

std::string Joint(const std::string& type, const std::string& inner) {
  return std::string(kLinks) + "<joint name=\"j\" type=\"" + type + "\"><parent link=\"a\"/><child link=\"b\"/>" +
         inner + "</joint>";
}

const char* const kLimit = R"(<limit lower="-1" upper="1" velocity="1" effort="1"/>)";

std::string LinkWith(const std::string& inner) { return Robot("<link name=\"a\">" + inner + "</link>"); }

std::string Collision(const std::string& geometry) {
  return LinkWith("<collision name=\"c\"><geometry>" + geometry + "</geometry></collision>");
}

std::string Inertial(const std::string& mass, const std::string& inertia) {
  return LinkWith("<inertial><mass value=\"" + mass + "\"/><inertia " + inertia + "/></inertial>");
}

const char* const kUnitInertia = R"(ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0")";

// Parses `xml` as "bad.urdf" and expects both the file name and `message` in the error.
void ExpectError(const std::string& xml, const std::string& message) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotModel::FromUrdfString(xml, "bad.urdf"), std::runtime_error, "URDF 'bad.urdf': ");
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotModel::FromUrdfString(xml, "bad.urdf"), std::runtime_error, message);
}

TEST(UrdfErrorsTest, MissingOrUnreadableFile) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotModel::FromUrdfFile("/no/such/dir/robot.urdf"), std::runtime_error,
                                  "URDF file '/no/such/dir/robot.urdf' does not exist");
  const std::string dir = std::filesystem::temp_directory_path().string();
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotModel::FromUrdfFile(dir), std::runtime_error,
                                  "URDF file '" + dir + "' is a directory");
}

TEST(UrdfErrorsTest, XmlSyntaxNamesLineAndColumn) {
  ExpectError("<robot name=\"r\">\n  <link name=\"a\">\n</robot>", "XML error at line ");
  ExpectError("", "XML error");
  ExpectError("<model/>", "no <robot> element");
}

TEST(UrdfErrorsTest, UnsupportedAndUnknownJointTypes) {
  ExpectError(Robot(Joint("floating", "")), "joint 'j': type 'floating' is not supported");
  ExpectError(Robot(Joint("planar", "")), "joint 'j': type 'planar' is not supported");
  ExpectError(Robot(Joint("ball", "")), "Joint [j] has no known type [ball]");
}

TEST(UrdfErrorsTest, JointLimits) {
  ExpectError(Robot(Joint("revolute", "")), "Joint [j] is of type REVOLUTE but it does not specify limits");
  ExpectError(Robot(Joint("prismatic", "")), "Joint [j] is of type PRISMATIC without limits");
  ExpectError(Robot(Joint("revolute", R"(<limit lower="0" upper="1" effort="1"/>)")), "joint limit: no velocity");
  ExpectError(Robot(Joint("revolute", R"(<limit lower="0" upper="1" velocity="1"/>)")), "joint limit: no effort");
  ExpectError(Robot(Joint("revolute", R"(<limit lower="x" upper="1" velocity="1" effort="1"/>)")),
              "lower value (x) is not a valid float");
  ExpectError(Robot(Joint("revolute", R"(<limit lower="1" upper="-1" velocity="1" effort="1"/>)")),
              "joint 'j': position limits must be finite with lower <= upper, got [1, -1]");
  ExpectError(Robot(Joint("revolute", R"(<limit lower="-1" upper="1" velocity="-2" effort="1"/>)")),
              "joint 'j': velocity limit must be >= 0, got -2");
  ExpectError(Robot(Joint("revolute", R"(<limit lower="-1" upper="1" velocity="1" effort="-5"/>)")),
              "joint 'j': effort limit must be >= 0, got -5");
}

TEST(UrdfErrorsTest, JointGeometry) {
  ExpectError(Robot(Joint("revolute", std::string(kLimit) + R"(<axis xyz="0 0 0"/>)")),
              "joint 'j': axis must be non-zero and finite, got 0 0 0");
  ExpectError(Robot(Joint("fixed", R"(<origin xyz="nan 0 0"/>)")), "Malformed parent origin element for joint [j]");
  ExpectError(Robot(Joint("fixed", R"(<origin rpy="0 0"/>)")), "joint [j]");
}

TEST(UrdfErrorsTest, Mimic) {
  ExpectError(Robot(Joint("prismatic", std::string(kLimit) + R"(<mimic joint="zz"/>)")),
              "joint 'j': mimic joint 'zz' does not exist");
  ExpectError(Robot(Joint("prismatic", std::string(kLimit) + R"(<mimic joint="j"/>)")),
              "joint 'j': mimic names the joint itself");
}

TEST(UrdfErrorsTest, TreeStructure) {
  ExpectError(Robot(std::string(kLinks) + R"(<joint name="j" type="fixed"><parent link="a"/><child link="c"/></joint>)"),
              "child link [c] of joint [j] not found");
  ExpectError(Robot(R"(<link name="a"/><link name="a"/>)"), "link 'a' is not unique");
  ExpectError(Robot(kLinks), "Two root links found: [a] and [b]");
  ExpectError(Robot(std::string(kLinks) + R"(<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
                                              <joint name="k" type="fixed"><parent link="b"/><child link="a"/></joint>)"),
              "No root link found");
  ExpectError(Robot(""), "No link elements found");
}

TEST(UrdfErrorsTest, Inertials) {
  ExpectError(Inertial("-1", kUnitInertia), "link 'a': mass must be finite and >= 0, got -1 kg");
  ExpectError(Inertial("inf", kUnitInertia), "mass [inf] is not a float");
  // urdfdom logs this one and would silently drop the inertial; it fails the load here.
  ExpectError(LinkWith(R"(<inertial><mass value="1"/></inertial>)"), "Inertial element must have inertia element");
  ExpectError(Inertial("1", R"(ixx="1" iyy="1" izz="3" ixy="0" ixz="0" iyz="0")"),
              "link 'a': inertia is not physically valid (principal moments 1 1 3 kg m^2");
  ExpectError(Inertial("1", R"(ixx="-1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0")"), "link 'a': inertia is not physically valid");
}

TEST(UrdfErrorsTest, CollisionGeometry) {
  ExpectError(Collision(R"(<box size="0 1 1"/>)"), "link 'a': collision 0 ('c'): box size must be positive and finite, got 0 1 1");
  ExpectError(Collision(R"(<cylinder radius="-0.1" length="1"/>)"),
              "link 'a': collision 0 ('c'): cylinder radius and length must be positive and finite, got radius -0.1");
  ExpectError(Collision(R"(<cylinder radius="0.1" length="0"/>)"), "length 0");
  ExpectError(Collision(R"(<sphere radius="0"/>)"), "link 'a': collision 0 ('c'): sphere radius must be positive");
  ExpectError(Collision(R"(<mesh filename="a.stl" scale="1 0 1"/>)"), "mesh scale must be positive and finite, got 1 0 1");
  ExpectError(Collision("<mesh/>"), "Mesh must contain a filename attribute");
  ExpectError(Collision(R"(<cone radius="1"/>)"), "Unknown geometry type 'cone'");
  ExpectError(LinkWith("<collision></collision>"), "Could not parse collision element for Link [a]");
  ExpectError(LinkWith(R"(<collision><origin rpy="1 2"/><geometry><sphere radius="1"/></geometry></collision>)"),
              "Parser found 2 elements but 3 expected");
  ExpectError(LinkWith(R"(<visual><geometry><box size="1 1 -1"/></geometry></visual>)"),
              "link 'a': visual 0: box size must be positive");
}

TEST(UrdfErrorsTest, AGoodDocumentStillParses) {
  const RobotModel model = RobotModel::FromUrdfString(Robot(Joint("revolute", kLimit)));
  EXPECT_EQ(model.num_joints(), 1);
  EXPECT_EQ(model.GetJoint("j").type, JointType::kRevolute);
}

}  // namespace
}  // namespace tracepick::motion
