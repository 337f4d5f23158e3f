// The jaw labels checked by physics, as suction_physics_test.cc checks the pads': labelled
// antipodal pairs on a part resting on the table are tried with the Bullet plant's parallel jaw
// (fingers down from above, closing along the pair's axis with the jaw's 10 N, lift 0.15 m).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../bullet/arm_motion.h"
#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/common/frames.h"
#include "tracepick/perception/camera_projection.h"
#include "tracepick/plants/synthetic/dataset_generator.h"
#include "tracepick/plants/synthetic/grasp_labels.h"

namespace tracepick::synthetic {
namespace {

using bullet::CellWorld;

// The jaw's tcp (its fingertips) 5 mm below the pair's midpoint (not below the table top + 2 mm),
// the fingers closing along the pair's axis, lowered onto it from 10 cm above with the jaw open,
// closed with 10 N, then lifted 0.10 m. Of the two half-turns, the one whose vacuum pad (beside
// the fingers, its lip 10 mm below their tips; the labels model the fingers only) is farther
// from the part, as the grasp planner chooses. Whether the jaw still holds the part at the top,
// risen at least 8 of the 10 cm (a part held off its centre swings down a little as it tilts in
// the fingers).
bool JawLifts(CellWorld* world, const GraspPair& pair, const Eigen::Isometry3d& X_WP) {
  const double z0 = world->CalcPartPose(0).translation().z();
  const Eigen::Vector3d mid = X_WP * (0.5 * (pair.p1_P + pair.p2_P));
  Eigen::Vector3d closing = X_WP.linear() * pair.axis();
  closing.z() = 0.0;
  closing.normalize();
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = -Eigen::Vector3d::UnitZ();
  X_WT.linear().col(1) = closing;  // the UR10 model's fingers close along the tcp's y axis
  X_WT.linear().col(2) = z;
  X_WT.linear().col(0) = closing.cross(z);
  X_WT.translation() = mid;
  X_WT.translation().z() = std::max(mid.z() - 0.005, 0.002);
  const Eigen::Isometry3d X_TS = world->robot_model().CalcFixedPose("tool0", "tcp").inverse() *
                                 world->robot_model().CalcFixedPose("tool0", "tcp_s");
  const auto pad_distance = [&](const Eigen::Isometry3d& X) {
    return ((X * X_TS).translation() - X_WP.translation()).head<2>().norm();
  };
  const Eigen::Isometry3d X_turned = X_WT * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
  if (pad_distance(X_turned) > pad_distance(X_WT)) X_WT = X_turned;
  Eigen::Isometry3d X_above = X_WT;
  X_above.translation().z() += 0.10;
  plants::GripperCommand open;
  open.outside_grip = true;
  open.distance_mm = 40;
  open.speed_mm_s = 120;
  open.force_n = 10;
  world->SetGripperCommand(open);
  // Seeded from the plain tool-down pose there (the branch the pad tests use), then turned.
  world->SetArmPositions(bullet::testing::SolveIk(*world, "tcp", bullet::testing::ToolDown(X_above.translation())));
  world->SetArmPositions(bullet::testing::SolveIk(*world, "tcp", X_above));
  bullet::testing::Wait(world, 0.4);  // fully open
  bullet::testing::MoveTo(world, bullet::testing::SolveIk(*world, "tcp", X_WT), 0.8, 0.1);
  plants::GripperCommand close = open;
  close.distance_mm = 0;
  world->SetGripperCommand(close);
  bullet::testing::Wait(world, 0.6);
  bullet::testing::MoveTo(world, bullet::testing::SolveIk(*world, "tcp", X_above), 1.0, 0.3);
  const double rise = world->CalcPartPose(0).translation().z() - z0;
  std::cout << "  pair " << pair.width() * 1000 << " mm wide: rise " << rise * 1000 << " mm, jaw "
            << (world->gripper_state().object_detected ? "holds it" : "empty") << "\n";
  return rise > 0.08 && world->gripper_state().object_detected;
}

// The pairs a view from 0.45 m straight above the part labels (ProjectGraspLabels through the
// generator's SceneLabeler: both fingers free of the table and of the part itself, coming down
// along the view axis), matched back to the pairs by their contacts' pixels.
std::vector<GraspPair> PairsLabelledFromAbove(const PartGraspLabels& labels, const parts::PartType& type,
                                              const Eigen::Isometry3d& X_WP) {
  const PartSuctionLabels no_suction{type.name, {}, {}};
  GraspProjectionParams projection;
  projection.max_grasps = 10000;
  const SceneLabeler labeler(bullet::CellConfig{}, {SceneLabeler::Part{1, X_WP, &no_suction, &type, &labels}},
                             /*with_bin=*/false, GraspLabelParams{}, projection);
  const Eigen::Isometry3d X_WC = LookingDown(X_WP.translation() + Eigen::Vector3d(0.0, 0.0, 0.45));
  const perception::CameraIntrinsics K = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  const LabeledFrame frame = labeler.Label(X_WC, K, "0000", false, 0, ProjectionParams{});
  std::vector<GraspPair> kept;
  for (const perception::LabelMeShape& shape : frame.labels.shapes) {
    if (shape.label != perception::LabelKind::kGraspO) continue;
    for (const GraspPair& g : labels.pairs) {
      const auto pixel = [&](const Eigen::Vector3d& p_P) {
        return perception::RobotPointToPixel(X_WP * p_P, X_WC, K).uv;
      };
      if ((pixel(g.p1_P) - shape.points[0]).norm() < 1e-6 && (pixel(g.p2_P) - shape.points[1]).norm() < 1e-6) {
        kept.push_back(g);
        break;
      }
    }
  }
  return kept;
}

// Up to `count` pairs spread evenly over the list (good and marginal ranks both tried).
std::vector<GraspPair> SpreadSample(const std::vector<GraspPair>& pairs, int count) {
  std::vector<GraspPair> sample;
  for (int i = 0; i < count && !pairs.empty(); ++i) sample.push_back(pairs[pairs.size() * i / count]);
  return sample;
}

// The part settled on the table: the first of a few seeded scenes (random orientations when
// `random`) whose top view labels at least `min_pairs` pairs; nullopt when none does.
struct Settled {
  bullet::Scene scene;
  std::vector<GraspPair> labelled;
};
std::optional<Settled> SettleWithLabels(const parts::PartType& type, const PartGraspLabels& labels, bool random,
                                        size_t min_pairs) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Settled settled{bullet::GenerateTableScene(type, {0.35, 0.55}, seed, random), {}};
    settled.labelled = PairsLabelledFromAbove(labels, type, settled.scene.parts.at(0).X_WP);
    if (settled.labelled.size() >= min_pairs) return settled;
  }
  return std::nullopt;
}

// >= 95 % of a spread sample of the jaw labels a top view writes grip and lift the part: the
// motor as it rests upright (across its body, its flange, its shaft), the housing lying on a side
// (upright, its top closes the cavity and no pair can be reached from above).
TEST(GraspPhysicsTest, LabelledPairsLiftThePart) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  for (const auto& [name, random] : {std::pair{"motor", false}, std::pair{"housing", true}}) {
    SCOPED_TRACE(name);
    const parts::PartType& type = catalogue.Get(name);
    const PartGraspLabels labels = ComputeGraspLabels(type);
    const std::optional<Settled> settled = SettleWithLabels(type, labels, random, 3);
    ASSERT_TRUE(settled.has_value()) << "no settled pose with 3 pairs labelled from above";
    CellWorld world(bullet::CellConfig{}, settled->scene.parts);
    const Eigen::VectorXd rest = world.GetState();
    const Eigen::Isometry3d X_WP = world.CalcPartPose(0);
    const std::vector<GraspPair> sample = SpreadSample(settled->labelled, 6);
    int lifted = 0;
    for (const GraspPair& g : sample) {
      world.SetState(rest);
      lifted += JawLifts(&world, g, X_WP);
    }
    std::cout << name << ": " << lifted << " of " << sample.size() << " labelled pairs lifted\n";
    EXPECT_GE(lifted, std::ceil(0.95 * sample.size())) << lifted << " of " << sample.size() << " labels lifted";
  }
}

// The housing upright: its antipodal pairs across the 3 mm walls are geometrically valid but
// need a finger inside the closed cavity, so the top view labels none of them; tried anyway
// (the fingers come down on the top), they do not lift it.
TEST(GraspPhysicsTest, PairsTheTopViewDoesNotLabelDoNotLiftTheUprightHousing) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  const parts::PartType& housing = catalogue.Get("housing");
  const PartGraspLabels labels = ComputeGraspLabels(housing);
  const bullet::Scene scene = bullet::GenerateTableScene(housing, {0.35, 0.55}, 3, /*random_orientation=*/false);
  CellWorld world(bullet::CellConfig{}, scene.parts);
  const Eigen::Isometry3d X_WP = world.CalcPartPose(0);
  ASSERT_TRUE(PairsLabelledFromAbove(labels, housing, X_WP).empty());
  std::vector<GraspPair> level;  // closing horizontally, as a jaw from above would
  for (const GraspPair& g : labels.pairs) {
    if (std::abs((X_WP.linear() * g.axis()).z()) < std::sin(10.0 * M_PI / 180.0)) level.push_back(g);
  }
  const std::vector<GraspPair> sample = SpreadSample(level, 6);
  ASSERT_GE(sample.size(), 4u);
  const Eigen::VectorXd rest = world.GetState();
  int failed = 0;
  for (const GraspPair& g : sample) {
    world.SetState(rest);
    failed += !JawLifts(&world, g, X_WP);
  }
  EXPECT_GE(failed, static_cast<int>(sample.size()) - 1) << failed << " of " << sample.size() << " failed";
}

}  // namespace
}  // namespace tracepick::synthetic
