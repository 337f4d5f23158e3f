#include "tracepick/diagrams/pick_simulation.h"

#include <gtest/gtest.h>

#include "tracepick/plants/parts/part_catalogue.h"

namespace tracepick::diagrams {
namespace {

bool SameScene(const bullet::Scene& a, const bullet::Scene& b) {
  if (a.parts.size() != b.parts.size()) return false;
  for (size_t i = 0; i < a.parts.size(); ++i) {
    if (a.parts[i].type->name != b.parts[i].type->name) return false;
    if (!(a.parts[i].X_WP.matrix() == b.parts[i].X_WP.matrix())) return false;
  }
  return true;
}

PickSimulationConfig SmallBins(int pool) {
  PickSimulationConfig config;
  config.policy = ProposerPolicy::kPen;  // no networks to load
  config.parts_per_bin = 2;
  config.scene_pool = pool;
  return config;
}

TEST(PickSimulationTest, WithoutAPoolEveryTrialSettlesItsOwnScene) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  const PickSimulation fresh(SmallBins(0), catalogue, 3);
  const PickSimulation pooled(SmallBins(2), catalogue, 3);
  // Scene i of a run without a pool is scene i of any pool that holds it, settled anew per call.
  EXPECT_TRUE(SameScene(*fresh.SceneForTrial(1), *pooled.SceneForTrial(1)));
  EXPECT_TRUE(SameScene(*fresh.SceneForTrial(1), *fresh.SceneForTrial(1)));
  EXPECT_NE(fresh.SceneForTrial(1).get(), fresh.SceneForTrial(1).get());
  // Trial 3 reuses the pool's scene 1, but gets its own bin without a pool.
  EXPECT_EQ(pooled.SceneForTrial(3).get(), pooled.SceneForTrial(1).get());
  EXPECT_FALSE(SameScene(*fresh.SceneForTrial(3), *fresh.SceneForTrial(1)));
}

// The tracker is most exact at its stations' sweet spot. By default the stations are set up
// around the work area: the sweet spot is the centre of the bin's floor, and the lighthouse
// error there is tracker_sigma_m alone. A sweet spot given in the config is kept.
TEST(PickSimulationTest, TheTrackerIsBestAtTheBinUnlessTheConfigSaysWhere) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  const PickSimulation simulation(SmallBins(1), catalogue, 3);
  const Eigen::Vector3d bin_floor = simulation.cell().bin.X_RB.translation();
  EXPECT_TRUE(simulation.config().pen_operator.sweet_spot_P.isApprox(bin_floor, 1e-12))
      << simulation.config().pen_operator.sweet_spot_P.transpose();
  EXPECT_GT(bin_floor.norm(), 0.5);  // not the robot base, where the tracker frame starts
  PickSimulationConfig placed = SmallBins(1);
  placed.pen_operator.sweet_spot_P = Eigen::Vector3d(0.2, 0.1, 0.0);
  EXPECT_EQ(PickSimulation(placed, catalogue, 3).config().pen_operator.sweet_spot_P, Eigen::Vector3d(0.2, 0.1, 0.0));
}

}  // namespace
}  // namespace tracepick::diagrams
