#include "tracepick/systems/motion/collision/collision_checker.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::motion {
namespace {

using test::AddTable;
using test::PickPose;
using test::Q;
using test::ToolDownAt;
using test::Translation;
using test::Upright;
using test::Ur10Model;

// A bin in front of the robot, below the picking pose: 0.4 x 0.5 m inside, 0.25 m deep, 10 mm
// walls, standing on the table. Its +x wall's inner face is at x = -0.55, the rim at z = 0.26.
double kNaN() { return std::numeric_limits<double>::quiet_NaN(); }

constexpr double kBinX = -0.75, kBinY = -0.16, kRim = 0.26;

void AddTestBin(CollisionChecker* checker) {
  checker->AddBin("bin", Translation(kBinX, kBinY, 0.01), Eigen::Vector3d(0.4, 0.5, 0.25), 0.01);
}

TEST(CollisionCheckerTest, DefaultAllowedPairsAreAdjacentAndRigidLinks) {
  CollisionChecker checker(Ur10Model());
  EXPECT_EQ(checker.num_positions(), 7);
  EXPECT_TRUE(checker.IsCollisionAllowed("base_link", "shoulder_link"));
  EXPECT_TRUE(checker.IsCollisionAllowed("upper_arm_link", "forearm_link"));
  // Adjacent through the frames without geometry (flange, tool0).
  EXPECT_TRUE(checker.IsCollisionAllowed("wrist_3_link", "gripper_body"));
  EXPECT_TRUE(checker.IsCollisionAllowed("finger_left_link", "gripper_body"));
  // Not adjacent, but joined by fixed joints only.
  EXPECT_TRUE(checker.IsCollisionAllowed("camera_mount_link", "vacuum_pad_link"));
  EXPECT_TRUE(checker.IsCollisionAllowed("wrist_3_link", "camera_mount_link"));
  // Everything else is checked.
  EXPECT_FALSE(checker.IsCollisionAllowed("upper_arm_link", "wrist_1_link"));
  EXPECT_FALSE(checker.IsCollisionAllowed("forearm_link", "gripper_body"));
  EXPECT_FALSE(checker.IsCollisionAllowed("finger_left_link", "finger_right_link"));
  for (const auto& e : checker.allowed_collisions().entries()) {
    EXPECT_TRUE(e.reason == AllowedCollisionReason::kAdjacent || e.reason == AllowedCollisionReason::kRigid) << e.a << " " << e.b;
  }
}

TEST(CollisionCheckerTest, HomeAndTypicalConfigurationsAreFreeAboveTheTable) {
  CollisionChecker checker(Ur10Model());
  AddTable(&checker);
  for (const Eigen::VectorXd& q : {Upright(), PickPose(), Q(0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0, 0.001),
                                   Q(1.2, -1.9, 1.4, -1.1, -M_PI / 2, 0.7, 0.02), ToolDownAt({-0.7, -0.2, 0.1}),
                                   ToolDownAt({-0.4, 0.6, 0.3}), ToolDownAt({-0.3, -0.7, 0.05})}) {
    const CollisionResult result = checker.CheckConfiguration(q);
    EXPECT_FALSE(result.in_collision) << q.transpose() << "\n" << result.ToString();
    EXPECT_FALSE(checker.IsInCollision(q));
    EXPECT_TRUE(result.pairs.empty());
    EXPECT_GT(checker.MinimumDistance(q).distance, 0.0) << q.transpose();
  }
}

TEST(CollisionCheckerTest, ToolDrivenIntoTheTableNamesTheLinksAndTable) {
  CollisionChecker checker(Ur10Model());
  AddTable(&checker);
  // Jaw tips 30 mm below the table top: the fingers and the vacuum pad are in the table, the
  // gripper body (its lower face 60 mm above the tips) is not.
  const Eigen::VectorXd q = ToolDownAt({-0.7, -0.2, -0.03});
  const CollisionResult result = checker.CheckConfiguration(q);
  ASSERT_TRUE(result.in_collision);
  EXPECT_TRUE(checker.IsInCollision(q));
  EXPECT_TRUE(result.HasPair("finger_left_link", "table")) << result.ToString();
  EXPECT_TRUE(result.HasPair("finger_right_link", "table"));
  EXPECT_TRUE(result.HasPair("vacuum_pad_link", "table"));
  EXPECT_FALSE(result.Involves("gripper_body"));
  EXPECT_FALSE(result.Involves("base_link"));  // allowed
  for (const CollisionPair& pair : result.pairs) {
    EXPECT_EQ(pair.kind_a, CollisionBodyKind::kRobotLink);
    EXPECT_EQ(pair.body_b, "table");
    EXPECT_EQ(pair.kind_b, CollisionBodyKind::kEnvironment);
    EXPECT_EQ(pair.shape_b, "#0");  // an unnamed single shape
  }
  std::set<std::string> names;
  for (const CollisionPair& pair : result.pairs) names.insert(pair.ToString());
  EXPECT_EQ(names.count("vacuum_pad_link/pad_L vs table/#0"), 1u);  // the pad's shapes
  EXPECT_EQ(names.count("vacuum_pad_link/tube vs table/#0"), 1u);
  EXPECT_EQ(checker.MinimumDistance(q).distance, 0.0);

  // The whole arm pushed down through the table.
  const CollisionResult down = checker.CheckConfiguration(Q(0, 0.3, 0, 0, 0, 0));
  EXPECT_TRUE(down.HasPair("upper_arm_link", "table")) << down.ToString();
  EXPECT_TRUE(down.HasPair("forearm_link", "table"));
}

TEST(CollisionCheckerTest, SelfCollisionOfTheFoldedArmIsNamed) {
  CollisionChecker checker(Ur10Model());
  // Wrist 2 turns the gripper back into the forearm tube.
  EXPECT_FALSE(checker.IsInCollision(Q(0, -M_PI / 2, 1.2, 0.5, -M_PI / 2, 0)));
  const CollisionResult wrist = checker.CheckConfiguration(Q(0, -M_PI / 2, 1.2, 0.5, -2.0, 0));
  ASSERT_TRUE(wrist.in_collision);
  EXPECT_TRUE(wrist.HasPair("forearm_link", "gripper_body")) << wrist.ToString();
  for (const CollisionPair& pair : wrist.pairs) {
    EXPECT_EQ(pair.body_a, "forearm_link") << pair.ToString();  // the lower link first
    EXPECT_EQ(pair.kind_b, CollisionBodyKind::kRobotLink);
  }
  // The elbow folded (2.8 rad) puts the wrist onto the upper arm and shoulder.
  const CollisionResult elbow = checker.CheckConfiguration(Q(0, -M_PI / 2, 2.8, 0, 0, 0));
  EXPECT_TRUE(elbow.HasPair("upper_arm_link", "wrist_2_link")) << elbow.ToString();
  EXPECT_TRUE(elbow.HasPair("upper_arm_link", "gripper_body"));
  EXPECT_TRUE(elbow.HasPair("shoulder_link", "wrist_2_link"));
  EXPECT_FALSE(elbow.HasPair("upper_arm_link", "forearm_link"));  // adjacent: never reported
}

TEST(CollisionCheckerTest, AdjacentPairsAreIgnoredUntilDisallowed) {
  CollisionChecker checker(Ur10Model());
  // The shoulder's pan housing reaches 4 mm into the base plate in every configuration, and the
  // gripper body sits on the flange.
  EXPECT_FALSE(checker.IsInCollision(PickPose()));
  EXPECT_TRUE(checker.DisallowCollision("base_link", "shoulder_link"));
  const CollisionResult result = checker.CheckConfiguration(PickPose());
  ASSERT_TRUE(result.in_collision);
  ASSERT_EQ(result.pairs.size(), 2u) << result.ToString();
  EXPECT_EQ(result.pairs[0].ToString(), "base_link/base_plate vs shoulder_link/pan_housing");
  EXPECT_EQ(result.pairs[1].ToString(), "base_link/base_plate vs shoulder_link/lift_housing");
  checker.AllowCollision("shoulder_link", "base_link");
  EXPECT_FALSE(checker.IsInCollision(PickPose()));
}

TEST(CollisionCheckerTest, GripperInsideTheBinHitsAWallBelowTheRimOnly) {
  CollisionChecker checker(Ur10Model());
  AddTable(&checker);
  AddTestBin(&checker);
  EXPECT_EQ(checker.GetObjectNames(), (std::vector<std::string>{"table", "bin"}));
  // Centred in the bin, 10 cm above the floor: free.
  const Eigen::VectorXd centre = ToolDownAt({kBinX, kBinY, 0.12});
  EXPECT_FALSE(checker.IsInCollision(centre)) << checker.CheckConfiguration(centre).ToString();
  // 5 cm from the +x wall (the body is 12 cm long along x): the body and the pad cross it.
  const Eigen::VectorXd wall = ToolDownAt({-0.60, kBinY, 0.12});
  const CollisionResult result = checker.CheckConfiguration(wall);
  ASSERT_TRUE(result.in_collision);
  EXPECT_TRUE(result.HasPair("gripper_body", "bin")) << result.ToString();
  for (const CollisionPair& pair : result.pairs) {
    EXPECT_EQ(pair.body_b, "bin");
    EXPECT_EQ(pair.shape_b, "wall_+x") << pair.ToString();
  }
  // The same x, y with the pad tip (10 mm below the jaw tips) 20 mm above the rim: free.
  const Eigen::VectorXd above = ToolDownAt({-0.60, kBinY, kRim + 0.03});
  EXPECT_FALSE(checker.IsInCollision(above)) << checker.CheckConfiguration(above).ToString();
  const DistanceResult clearance = checker.MinimumDistanceToEnvironment(above);
  EXPECT_NEAR(clearance.distance, 0.02, 1e-6);
  EXPECT_EQ(clearance.pair.ToString(), "vacuum_pad_link/pad_L vs bin/wall_+x");
  // Just below the rim it touches the wall again.
  EXPECT_TRUE(checker.IsInCollision(ToolDownAt({-0.60, kBinY, kRim + 0.005})));
}

TEST(CollisionCheckerTest, BinIsMovableAndRemovable) {
  CollisionChecker checker(Ur10Model());
  AddTestBin(&checker);
  const Eigen::VectorXd wall = ToolDownAt({-0.60, kBinY, 0.12});
  ASSERT_TRUE(checker.IsInCollision(wall));
  checker.SetObjectPose("bin", Translation(kBinX + 0.05, kBinY, 0.01));  // the +x wall moves 5 cm away
  EXPECT_FALSE(checker.IsInCollision(wall));
  checker.SetObjectPose("bin", Translation(kBinX, kBinY, 0.01));
  EXPECT_TRUE(checker.IsInCollision(wall));
  checker.RemoveObject("bin");
  EXPECT_FALSE(checker.HasObject("bin"));
  EXPECT_FALSE(checker.IsInCollision(wall));
}

TEST(CollisionCheckerTest, ExtraAllowedPairsAndAttachedParts) {
  CollisionChecker checker(Ur10Model());
  AddTable(&checker);
  const Eigen::VectorXd q = ToolDownAt({-0.7, -0.2, -0.03});
  checker.AllowCollision("finger_left_link", "table");
  checker.AllowCollision("finger_right_link", "table");
  const CollisionResult result = checker.CheckConfiguration(q);
  // Only the pad's shapes remain: its tube and every cup (this checker sees all three cups).
  ASSERT_EQ(result.pairs.size(), 6u) << result.ToString();
  EXPECT_TRUE(result.pairs[0].Is("vacuum_pad_link", "table"));

  // A 6 cm part held between the jaws, centred on their tips (tcp): it moves with the gripper.
  CollisionChecker held(Ur10Model());
  AddTable(&held);
  held.AttachObject("part", "tcp", Geometry::Box(0.06, 0.02, 0.06), Translation(0, 0, 0));
  EXPECT_TRUE(held.IsCollisionAllowed("part", "gripper_body"));  // rigidly joined to tcp
  EXPECT_FALSE(held.IsCollisionAllowed("part", "finger_left_link"));
  const Eigen::VectorXd open = ToolDownAt({-0.7, -0.2, 0.2}, 0.02);
  EXPECT_FALSE(held.IsInCollision(open)) << held.CheckConfiguration(open).ToString();
  // Closing the jaws onto it is a collision until the fingers are allowed to touch it.
  const Eigen::VectorXd closed = ToolDownAt({-0.7, -0.2, 0.2}, 0.005);
  const CollisionResult squeeze = held.CheckConfiguration(closed);
  EXPECT_TRUE(squeeze.HasPair("finger_left_link", "part")) << squeeze.ToString();
  EXPECT_EQ(squeeze.pairs[0].kind_b, CollisionBodyKind::kAttached);
  held.AllowCollision("part", "finger_left_link");
  held.AllowCollision("part", "finger_right_link");
  EXPECT_FALSE(held.IsInCollision(closed));
  // Lowered until the part (its underside 30 mm below the jaw tips) reaches 10 mm into the
  // table, the pad tip still 10 mm above it.
  const CollisionResult low = held.CheckConfiguration(ToolDownAt({-0.7, -0.2, 0.02}, 0.005));
  ASSERT_TRUE(low.in_collision);
  EXPECT_EQ(low.pairs[0].ToString(), "part/#0 vs table/#0") << low.ToString();
  EXPECT_EQ(low.pairs[0].kind_a, CollisionBodyKind::kAttached);
  held.RemoveObject("part");
  EXPECT_FALSE(held.IsCollisionAllowed("tcp", "table"));
}

TEST(CollisionCheckerTest, MinimumDistanceToAKnownObstacle) {
  CollisionChecker checker(Ur10Model());
  // The wrist-3 housing ends 10.2 mm short of the flange face, where the gripper body starts.
  const DistanceResult self = checker.MinimumDistance(PickPose());
  EXPECT_NEAR(self.distance, 0.0922 - (0.0175 + 0.0645), 1e-6);
  EXPECT_EQ(self.pair.ToString(), "wrist_2_link/wrist_3_housing vs gripper_body/housing");
  EXPECT_FALSE(checker.MinimumDistanceToEnvironment(PickPose()).has_pair);  // no environment yet
  EXPECT_EQ(checker.MinimumDistanceToEnvironment(PickPose()).distance, std::numeric_limits<double>::infinity());
  // A sphere 5 cm straight below the pad tip (tcp_s) with the tool pointing down.
  const Eigen::VectorXd q = ToolDownAt({-0.7, -0.2, 0.3});
  const Eigen::Vector3d tip = checker.link_poses().CalcPose(q, "tcp_s").translation();
  checker.AddEnvironmentObject("ball", Geometry::Sphere(0.02), Translation(tip.x(), tip.y(), tip.z() - 0.07));
  const DistanceResult d = checker.MinimumDistanceToEnvironment(q);
  ASSERT_TRUE(d.has_pair);
  EXPECT_NEAR(d.distance, 0.05, 1e-4);
  EXPECT_EQ(d.pair.ToString(), "vacuum_pad_link/pad_L vs ball/#0");
  EXPECT_NEAR((d.p_R_a - tip).norm(), 0.0, 2e-3);  // on the pad's lower face, below the axis
  EXPECT_NEAR(d.p_R_b.z(), tip.z() - 0.05, 1e-4);
  EXPECT_NEAR(d.distance, (d.p_R_a - d.p_R_b).norm(), 1e-4);
}

TEST(CollisionCheckerTest, MeshObjectsCollideLikeTheirShape) {
  // A 0.2 m cube as OBJ, with its centre at the frame origin.
  const std::string path = ::testing::TempDir() + "tracepick_cube.obj";
  {
    std::ofstream out(path);
    for (int i = 0; i < 8; ++i) out << "v " << (i & 1 ? 0.1 : -0.1) << " " << (i & 2 ? 0.1 : -0.1) << " " << (i & 4 ? 0.1 : -0.1) << "\n";
    out << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  CollisionChecker checker(Ur10Model());
  const Eigen::VectorXd q = ToolDownAt({-0.7, -0.2, 0.3});
  checker.AddEnvironmentObject("cube", Geometry::Mesh(path), Translation(-0.7, -0.2, 0.3 - 0.12));
  EXPECT_FALSE(checker.IsInCollision(q));  // its top 10 mm below the pad tip
  EXPECT_NEAR(checker.MinimumDistanceToEnvironment(q).distance, 0.01, 1e-6);
  checker.SetObjectPose("cube", Translation(-0.7, -0.2, 0.3 - 0.09));
  const CollisionResult result = checker.CheckConfiguration(q);
  EXPECT_TRUE(result.HasPair("vacuum_pad_link", "cube")) << result.ToString();

  // A robot whose link mesh is missing fails at construction, naming link and file.
  std::vector<RobotLink> links(1);
  links[0].name = "base";
  links[0].collisions.push_back(Shape{"shell", Eigen::Isometry3d::Identity(), Geometry::Mesh("/nonexistent/base.stl")});
  const RobotModel model("meshy", links, {});
  TRACEPICK_EXPECT_THROWS_MESSAGE(CollisionChecker{model}, std::runtime_error,
                                  "link 'base': shape 'shell': /nonexistent/base.stl: cannot open mesh file");
}

TEST(CollisionCheckerTest, SamplingPassFindsNeverAndAlwaysPairs) {
  // The UR10 with a sphere on wrist_1_link that always overlaps wrist_2_link's housing.
  CollisionChecker checker(Ur10Model());
  checker.AttachObject("cable_guide", "wrist_1_link", Geometry::Sphere(0.06), Translation(0, -0.1157, 0));
  const auto pairs = checker.ComputeDefaultAllowedPairs(1000, 42);
  std::map<std::pair<std::string, std::string>, AllowedCollisionReason> found;
  for (const auto& e : pairs) found.emplace(std::make_pair(e.a, e.b), e.reason);
  auto reason = [&](const std::string& a, const std::string& b) {
    auto it = found.find({a, b});
    if (it == found.end()) it = found.find({b, a});
    return it == found.end() ? std::string("checked") : std::string(to_string(it->second));
  };
  EXPECT_EQ(reason("wrist_2_link", "cable_guide"), "always");
  EXPECT_EQ(reason("finger_left_link", "finger_right_link"), "never");  // they only meet fully closed
  EXPECT_EQ(reason("finger_left_link", "vacuum_pad_link"), "never");
  EXPECT_EQ(reason("upper_arm_link", "wrist_2_link"), "checked");  // the folded elbow
  EXPECT_EQ(reason("forearm_link", "gripper_body"), "checked");
  // Already-allowed pairs are not proposed again; the result is deterministic per seed.
  EXPECT_EQ(reason("base_link", "shoulder_link"), "checked");
  const auto again = checker.ComputeDefaultAllowedPairs(1000, 42);
  ASSERT_EQ(again.size(), pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(again[i].a + again[i].b, pairs[i].a + pairs[i].b);
  checker.AllowCollisions(pairs);
  EXPECT_TRUE(checker.IsCollisionAllowed("cable_guide", "wrist_2_link"));
  EXPECT_EQ(checker.allowed_collisions().entries().size(),
            pairs.size() + CollisionChecker(Ur10Model()).allowed_collisions().size() + 1);  // + cable_guide-wrist_1_link
}

TEST(CollisionCheckerTest, CopiesAreIndependent) {
  CollisionChecker checker(Ur10Model());
  AddTestBin(&checker);
  CollisionChecker copy = checker;
  const Eigen::VectorXd wall = ToolDownAt({-0.60, kBinY, 0.12});
  copy.RemoveObject("bin");
  EXPECT_TRUE(checker.IsInCollision(wall));
  EXPECT_FALSE(copy.IsInCollision(wall));
  CollisionChecker moved = std::move(checker);
  EXPECT_TRUE(moved.IsInCollision(wall));
  copy = moved;
  EXPECT_TRUE(copy.IsInCollision(wall));
}

TEST(CollisionCheckerTest, ReusedResultKeepsItsStorage) {
  CollisionChecker checker(Ur10Model());
  AddTable(&checker);
  CollisionResult result;
  checker.CheckConfiguration(ToolDownAt({-0.7, -0.2, -0.03}), &result);
  ASSERT_GE(result.pairs.size(), 3u);
  const CollisionPair* storage = result.pairs.data();
  checker.CheckConfiguration(PickPose(), &result);
  EXPECT_FALSE(result.in_collision);
  EXPECT_TRUE(result.pairs.empty());
  checker.CheckConfiguration(ToolDownAt({-0.7, -0.2, -0.02}), &result);
  EXPECT_TRUE(result.in_collision);
  EXPECT_EQ(result.pairs.data(), storage);
}

TEST(CollisionCheckerTest, BadInputGivesClearErrors) {
  CollisionChecker checker(Ur10Model());
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckConfiguration(Eigen::VectorXd::Zero(6)), std::logic_error,
                                  "q has 6 entries, expected 7");
  Eigen::VectorXd q = PickPose();
  q[4] = std::numeric_limits<double>::quiet_NaN();
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.IsInCollision(q), std::logic_error, "q[4] (wrist_2_joint) is not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.MinimumDistance(q), std::logic_error, "not finite");
  q[4] = std::numeric_limits<double>::infinity();
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckConfiguration(q), std::logic_error, "not finite");

  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AllowCollision("wrist_4_link", "table"), std::logic_error,
                                  "'wrist_4_link' is neither a link of robot model 'ur10_modular_gripper' nor an");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AllowCollision("tcp", "tcp"), std::logic_error, "with itself");
  AllowedCollisionMatrix acm;
  acm.Allow("base_link", "gripper");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.SetAllowedCollisions(acm), std::logic_error, "'gripper' is neither");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AllowCollisions({{"base_link", "table", AllowedCollisionReason::kUser}}),
                                  std::logic_error, "'table' is neither");
  EXPECT_TRUE(checker.IsCollisionAllowed("base_link", "shoulder_link"));  // nothing half-applied

  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("table", Geometry::Box(1.0, 0.0, 0.05), Translation(0, 0, 0)),
                                  std::logic_error, "environment object 'table': shape '#0': box size must be positive and finite, got 1 0 0.05");
  EXPECT_FALSE(checker.HasObject("table"));
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("post", Geometry::Cylinder(0.05, -1.0), Translation(0, 0, 0)),
                                  std::logic_error, "cylinder radius and length must be positive");
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      checker.AddEnvironmentObject("ball", Geometry::Sphere(std::numeric_limits<double>::quiet_NaN()), Translation(0, 0, 0)),
      std::logic_error, "sphere radius must be positive");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("", Geometry::Sphere(0.1), Translation(0, 0, 0)),
                                  std::logic_error, "needs a name");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("wrist_1_link", Geometry::Sphere(0.1), Translation(0, 0, 0)),
                                  std::logic_error, "'wrist_1_link': the name is already used by a robot link");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("empty", std::vector<Shape>{}, Translation(0, 0, 0)),
                                  std::logic_error, "'empty' has no shapes");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("ball", Geometry::Sphere(0.1), Translation(0, kNaN(), 0)),
                                  std::logic_error, "environment object 'ball': pose is not finite");
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("ball", Geometry::Sphere(0.1), sheared), std::logic_error,
                                  "not a rotation matrix");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddEnvironmentObject("blob", Geometry::Mesh(::testing::TempDir() + "no_such.stl"),
                                                               Translation(0, 0, 0)),
                                  std::runtime_error, "environment object 'blob': shape '#0': ");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddBin("bin", Translation(0, 0, 0), Eigen::Vector3d(0.4, 0.5, 0.0), 0.01),
                                  std::logic_error, "bin 'bin': inner size and wall thickness must be positive and finite, got inner size 0.4 0.5 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddBin("bin", Translation(0, 0, 0), Eigen::Vector3d(0.4, 0.5, 0.2), -0.01),
                                  std::logic_error, "wall thickness -0.01");
  checker.AddBin("bin", Translation(0, 0, 0), Eigen::Vector3d(0.4, 0.5, 0.2), 0.01);
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AddBin("bin", Translation(0, 0, 0), Eigen::Vector3d(0.4, 0.5, 0.2), 0.01),
                                  std::logic_error, "'bin': the name is already used by another object");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.AttachObject("part", "gripper", Geometry::Sphere(0.02), Translation(0, 0, 0)),
                                  std::logic_error, "attached object 'part': robot model 'ur10_modular_gripper' has no link 'gripper'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.RemoveObject("base_link"), std::logic_error, "('base_link' is a robot link)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.RemoveObject("tray"), std::logic_error, "no environment or attached object 'tray'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.SetObjectPose("tray", Translation(0, 0, 0)), std::logic_error, "'tray'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.ComputeDefaultAllowedPairs(0, 1), std::logic_error, "samples must be >= 1, got 0");
}

}  // namespace
}  // namespace tracepick::motion
