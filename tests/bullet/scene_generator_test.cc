#include "tracepick/plants/bullet/scene_generator.h"

#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "arm_motion.h"
#include "test_parts.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::bullet {
namespace {

bool BitIdentical(const Scene& a, const Scene& b) {
  if (a.parts.size() != b.parts.size()) return false;
  for (size_t i = 0; i < a.parts.size(); ++i) {
    if (a.parts[i].id != b.parts[i].id || a.parts[i].type->name != b.parts[i].type->name) return false;
    if (a.parts[i].asleep != b.parts[i].asleep) return false;
    if (std::memcmp(a.parts[i].X_WP.matrix().data(), b.parts[i].X_WP.matrix().data(), sizeof(double) * 16) != 0) return false;
  }
  return true;
}

TEST(SceneGeneratorTest, DropsCataloguePartsIntoTheBinDeterministicallyOnAnyThread) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  BinSceneOptions options;
  options.num_parts = 4;
  options.seed = 42;
  const Scene a = GenerateBinScene(catalogue, options);
  Scene b;
  std::thread other([&] { b = GenerateBinScene(catalogue, options); });
  other.join();
  ASSERT_EQ(a.parts.size(), 4u);
  EXPECT_TRUE(BitIdentical(a, b));

  // Every part came to rest inside the bin, below the rim.
  const BinConfig bin;
  for (const PartInstance& p : a.parts) {
    const Eigen::Vector3d p_B = bin.X_RB.inverse() * p.X_WP.translation();
    EXPECT_LT(std::abs(p_B.x()), bin.inner_size.x() / 2) << p.type->name;
    EXPECT_LT(std::abs(p_B.y()), bin.inner_size.y() / 2) << p.type->name;
    EXPECT_GT(p_B.z(), 0.0) << p.type->name;
    EXPECT_LT(p_B.z(), bin.inner_size.z()) << p.type->name;
  }
  options.seed = 43;
  EXPECT_FALSE(BitIdentical(a, GenerateBinScene(catalogue, options)));
}

// A settled bin sleeps (Bullet deactivation), so stepping it costs little, and wakes when the arm
// reaches into it.
TEST(SceneGeneratorTest, ASettledBinStartsAsleepAndTheArmReachingInWakesIt) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  BinSceneOptions options;
  options.num_parts = 6;
  options.seed = 3;
  const Scene scene = GenerateBinScene(catalogue, options);
  for (const PartInstance& p : scene.parts) EXPECT_TRUE(p.asleep) << "part " << p.id << " (" << p.type->name << ")";

  CellWorld world({}, scene.parts);
  testing::Wait(&world, 0.2);
  for (int i = 0; i < world.num_parts(); ++i) {
    EXPECT_TRUE(world.IsPartAsleep(i)) << i;
    // Asleep = not simulated: exactly where the scene left it.
    EXPECT_TRUE(world.CalcPartPose(i).isApprox(scene.parts[i].X_WP, 1e-15)) << i;
  }
  // The tool down to 5 cm above the first part: the arm's links reach the pile's cluster.
  const Eigen::Vector3d p0 = scene.parts[0].X_WP.translation();
  const auto q = testing::SolveIk(world, "tcp", testing::ToolDown(p0 + Eigen::Vector3d(0, 0, 0.05)));
  testing::MoveTo(&world, q, 1.5, 0.05);
  int awake = 0;
  for (int i = 0; i < world.num_parts(); ++i) awake += !world.IsPartAsleep(i);
  EXPECT_GE(awake, 1);

  // Without sleeping, nothing starts asleep.
  CellConfig no_sleep;
  no_sleep.allow_sleeping = false;
  CellWorld awake_world(no_sleep, scene.parts);
  for (int i = 0; i < awake_world.num_parts(); ++i) EXPECT_FALSE(awake_world.IsPartAsleep(i)) << i;
}

TEST(SceneGeneratorTest, APartThatDoesNotFitInTheBinIsAClearError) {
  parts::PartCatalogue catalogue;
  catalogue.Add(*testing::MakeBoxPart({0.5, 0.1, 0.1}, 1.0, 0.5, "beam"));
  BinSceneOptions options;
  options.num_parts = 1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GenerateBinScene(catalogue, options), std::invalid_argument,
                                  "part 'beam' (bounding diameter 519.6");
  options.mix = {"nothing"};
  EXPECT_THROW(GenerateBinScene(catalogue, options), std::out_of_range);
  options.num_parts = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GenerateBinScene(catalogue, options), std::invalid_argument, "num_parts = -1");
}

TEST(SceneGeneratorTest, ASinglePartSettlesOnTheTable) {
  const auto box = testing::MakeBoxPart({0.1, 0.06, 0.04}, 0.3);
  const Scene scene = GenerateTableScene(*box, {0.2, 0.7}, 5, /*random_orientation=*/false);
  ASSERT_EQ(scene.parts.size(), 1u);
  EXPECT_NEAR(scene.parts[0].X_WP.translation().z(), 0.02, 1e-3);
  EXPECT_NEAR(scene.parts[0].X_WP.translation().x(), 0.2, 1e-3);
  // A random orientation lands on some face, still on the table.
  const Scene tumbled = GenerateTableScene(*box, {0.2, 0.7}, 6);
  const double z = tumbled.parts[0].X_WP.translation().z();
  EXPECT_TRUE(std::abs(z - 0.02) < 2e-3 || std::abs(z - 0.03) < 2e-3 || std::abs(z - 0.05) < 2e-3) << z;
}

}  // namespace
}  // namespace tracepick::bullet
