// The key check of the automatic labels: they are correct by physics. Labelled points on a part
// resting on the table are tried with the Bullet plant's vacuum (the same seal test, plus the
// plant's pull-off / peel / slide break criteria and the lift dynamics); rejected ones mostly fail.
#include <cmath>
#include <iostream>
#include <utility>
#include <memory>

#include <gtest/gtest.h>

#include "../bullet/arm_motion.h"
#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/synthetic/suction_labels.h"

namespace tracepick::synthetic {
namespace {

using bullet::CellWorld;
using plants::PadSize;

const parts::PartCatalogue& Catalogue() {
  static const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  return catalogue;
}

// The pad 0.5 mm off the surface at p_W with its axis along -n_W, vacuum on, lift 0.15 m.
// Returns the rise of the part.
double VacuumLift(CellWorld* world, const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W, PadSize pad) {
  const double z0 = world->CalcPartPose(0).translation().z();
  Eigen::Isometry3d X_WD = bullet::testing::ToolDown(p_W + 0.0005 * n_W);
  X_WD.linear() = Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), -n_W).toRotationMatrix() * X_WD.linear();
  world->SetArmPositions(bullet::testing::SolveIk(*world, "tcp_s", X_WD));
  plants::GripperCommand on;
  on.activate_module = true;
  on.pad = pad;
  world->SetGripperCommand(on);
  bullet::testing::Wait(world, 0.1);
  X_WD.translation().z() += 0.15;
  bullet::testing::MoveTo(world, bullet::testing::SolveIk(*world, "tcp_s", X_WD), 1.0, 0.3);
  return world->CalcPartPose(0).translation().z() - z0;
}

struct Trial {
  Eigen::Vector3d p_W, n_W;
};

// Up to `count` of the points (p_P, n_P) whose surface faces up (within 10 deg) at X_WP, spread
// evenly over the list (so good and marginal ranks are both tried).
template <typename Point>
std::vector<Trial> UpFacingSample(const std::vector<Point>& points, const Eigen::Isometry3d& X_WP, int count) {
  std::vector<Trial> up;
  for (const Point& p : points) {
    const Eigen::Vector3d n_W = X_WP.linear() * p.n_P;
    if (n_W.z() > std::cos(10.0 * M_PI / 180.0)) up.push_back(Trial{X_WP * p.p_P, n_W});
  }
  std::vector<Trial> sample;
  for (int i = 0; i < count && !up.empty(); ++i) {
    const size_t k = up.size() * i / count;
    if (sample.empty() || (sample.back().p_W - up[k].p_W).norm() > 1e-9) sample.push_back(up[k]);
  }
  return sample;
}

// Labels of pad L on parts resting flat: >= 95 % of a spread sample seal and lift 0.15 m. (The
// motor's pad-M labels are not in this list: the approach check models the pad, not the jaw
// fingers beside it, which hit the motor's shaft there and make the simulation unstable.)
TEST(SuctionPhysicsTest, LabelledPointsLiftThePart) {
  const std::pair<const char*, PadSize> cases[] = {{"gearwheel", PadSize::kLarge},
                                                   {"baseplate", PadSize::kLarge},
                                                   {"support_gearwheel", PadSize::kLarge},
                                                   {"housing", PadSize::kLarge}};
  for (const auto& [name, pad] : cases) {
    SCOPED_TRACE(name);
    const parts::PartType& type = Catalogue().Get(name);
    SuctionLabelParams params;
    params.candidates = 1500;
    const PartSuctionLabels labels = ComputeSuctionLabels(type, params);
    const bullet::Scene scene = bullet::GenerateTableScene(type, {0.35, 0.55}, 3, /*random_orientation=*/false);
    CellWorld world(bullet::CellConfig{}, scene.parts);
    const Eigen::VectorXd rest = world.GetState();
    const Eigen::Isometry3d X_WP = world.CalcPartPose(0);
    std::vector<SuctionPoint> of_pad;
    for (const SuctionPoint& s : labels.points) {
      if (s.pad == pad) of_pad.push_back(s);
    }
    const std::vector<Trial> good = UpFacingSample(of_pad, X_WP, 6);
    ASSERT_GE(good.size(), 3u) << "too few up-facing labels";
    int lifted = 0;
    for (const Trial& t : good) {
      world.SetState(rest);
      lifted += VacuumLift(&world, t.p_W, t.n_W, pad) > 0.14;
    }
    std::cout << name << " (pad " << plants::PadName(pad) << "): " << lifted << " of " << good.size() << " labelled points lifted\n";
    EXPECT_GE(lifted, std::ceil(0.95 * good.size())) << lifted << " of " << good.size() << " labels lifted";
  }
}

// Points rejected for pad L because the rim does not seal (out on the gear's tooth ring) mostly
// fail in the plant too.
TEST(SuctionPhysicsTest, RejectedToothPointsDoNotLiftTheGearwheel) {
  const parts::PartType& gear = Catalogue().Get("gearwheel");
  SuctionLabelParams params;
  params.candidates = 1500;
  const PartSuctionLabels labels = ComputeSuctionLabels(gear, params);
  const bullet::Scene scene = bullet::GenerateTableScene(gear, {0.35, 0.55}, 3, /*random_orientation=*/false);
  CellWorld world(bullet::CellConfig{}, scene.parts);
  const Eigen::VectorXd rest = world.GetState();
  const Eigen::Isometry3d X_WP = world.CalcPartPose(0);
  std::vector<RejectedPoint> teeth;
  for (const RejectedPoint& r : labels.rejected) {
    // The gear's faces are normal to P's z (its symmetry axis); the tooth ring starts at ~58 mm.
    if (r.pad == PadSize::kLarge && r.reason == RejectedPoint::Reason::kNoSeal && r.p_P.head<2>().norm() > 0.06) {
      teeth.push_back(r);
    }
  }
  const std::vector<Trial> bad = UpFacingSample(teeth, X_WP, 6);
  ASSERT_GE(bad.size(), 4u) << "too few up-facing rejected points on the teeth";
  int failed = 0;
  for (const Trial& t : bad) {
    world.SetState(rest);
    failed += VacuumLift(&world, t.p_W, t.n_W, PadSize::kLarge) < 0.01;
  }
  std::cout << failed << " of " << bad.size() << " rejected tooth points failed to lift\n";
  EXPECT_GE(failed, static_cast<int>(bad.size()) - 1) << failed << " of " << bad.size() << " rejected points failed";
}

}  // namespace
}  // namespace tracepick::synthetic
