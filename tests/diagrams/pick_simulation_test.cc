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

}  // namespace
}  // namespace tracepick::diagrams
