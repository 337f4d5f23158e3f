#include "tracepick/systems/tracepen/simulated_operator.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::tracepen {
namespace {

using systems::testing::PortHarness;

// An axis-aligned box [-a, a] x [-b, b] x [0, h] with outward normals, 12 triangles.
TriangleMesh Box(double a, double b, double h) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back((i & 1) ? a : -a, (i & 2) ? b : -b, (i & 4) ? h : 0.0);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

plants::PartPoses Scene() {
  plants::PartPoses parts(3);
  parts[0] = {1, "box", Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.0, 0.0))};
  parts[1] = {2, "box", Eigen::Isometry3d(Eigen::Translation3d(0.7, 0.1, 0.03))};  // on top: highest
  parts[2] = {3, "plate", Eigen::Isometry3d(Eigen::Translation3d(0.6, -0.2, 0.0))};
  return parts;
}

std::map<std::string, TriangleMesh> Meshes() { return {{"box", Box(0.04, 0.03, 0.02)}, {"plate", Box(0.05, 0.05, 0.005)}}; }

TEST(OperatorModelTest, TopmostAndNamedPoliciesChooseTheRightPart) {
  RandomGenerator rng(3);
  OperatorConfig config;
  const OperatorModel topmost(config, Meshes());
  const TouchSample t = topmost.Touch(Scene(), &rng);
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.part_id, 2);
  EXPECT_NEAR(t.p_R_intended.z(), 0.05, 1e-12);  // on the top face
  // Away from the edges by at least the margin.
  EXPECT_LE(std::abs(t.p_R_intended.x() - 0.7), 0.04 - config.edge_margin_m + 1e-12);
  EXPECT_LE(std::abs(t.p_R_intended.y() - 0.1), 0.03 - config.edge_margin_m + 1e-12);
  config.policy = TargetPolicy::kNamed;
  config.named_type = "plate";
  EXPECT_EQ(OperatorModel(config, Meshes()).Touch(Scene(), &rng).part_id, 3);
  config.named_type = "gear";
  const TouchSample none = OperatorModel(config, Meshes()).Touch(Scene(), &rng);
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.reason.find("no part of the named type 'gear'"), std::string::npos) << none.reason;
}

// The highest part stands on its edge (no face within max_tilt of up): the operator touches the
// next one down instead, as a person would.
TEST(OperatorModelTest, TopmostSkipsAPartWithNoFaceUp) {
  plants::PartPoses parts = Scene();
  parts[1].X_RP = Eigen::Translation3d(0.7, 0.1, 0.1) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY());
  RandomGenerator rng(3);
  const TouchSample t = OperatorModel(OperatorConfig{}, Meshes()).Touch(parts, &rng);
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_NE(t.part_id, 2);
}

// A person passes over a plate standing on its 5 mm edge (a face, but too narrow to touch) and
// over a part another one lies on (it would not come out), and touches the next part down.
TEST(OperatorModelTest, TopmostPassesOverAPlateOnItsEdgeAndAPartUnderAnother) {
  plants::PartPoses parts = Scene();
  // The plate (100 x 100 x 5 mm) on its edge, highest of all: its up-facing face is 5 mm wide.
  parts[2].X_RP = Eigen::Translation3d(0.6, -0.2, 0.05) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  RandomGenerator rng(3);
  TouchSample t = OperatorModel(OperatorConfig{}, Meshes()).Touch(parts, &rng);
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.part_id, 2);  // the box on top, not the plate
  // The plate flat across box 2's +x end (box 2's top at 50 mm): box 2 is under it, the plate
  // is free.
  parts[2].X_RP = Eigen::Isometry3d(Eigen::Translation3d(0.76, 0.1, 0.05));
  t = OperatorModel(OperatorConfig{}, Meshes()).Touch(parts, &rng);
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.part_id, 3);  // the plate on top
  // A box on the plate's far end: the plate is under it now, and that box is the free one.
  parts.push_back({4, "box", Eigen::Isometry3d(Eigen::Translation3d(0.79, 0.1, 0.055))});
  t = OperatorModel(OperatorConfig{}, Meshes()).Touch(parts, &rng);
  ASSERT_TRUE(t.ok) << t.reason;
  EXPECT_EQ(t.part_id, 4);
}

// kRandomFree spreads the touches over every part a person can touch, and never touches a part
// lying under another while a free one is left.
TEST(OperatorModelTest, RandomFreeSpreadsTouchesOverTheFreeParts) {
  OperatorConfig config;
  config.policy = TargetPolicy::kRandomFree;
  const OperatorModel model(config, Meshes());
  RandomGenerator rng(5);
  std::map<int, int> counts;
  for (int i = 0; i < 60; ++i) {
    const TouchSample t = model.Touch(Scene(), &rng);
    ASSERT_TRUE(t.ok) << t.reason;
    ++counts[t.part_id];
  }
  ASSERT_EQ(counts.size(), 3u);
  for (const auto& [id, n] : counts) EXPECT_GE(n, 10) << "part " << id;
  // A box lying on part 1: part 1 is never touched now (the box on it is, among the others).
  plants::PartPoses parts = Scene();
  parts.push_back({4, "box", Eigen::Isometry3d(Eigen::Translation3d(0.53, 0.0, 0.02))});
  counts.clear();
  for (int i = 0; i < 60; ++i) ++counts[model.Touch(parts, &rng).part_id];
  EXPECT_EQ(counts.count(1), 0u);
  EXPECT_GE(counts[4], 5);
}

// A part lying across another covers it: the operator touches only what is free from above.
TEST(OperatorModelTest, NeverTouchesACoveredPoint) {
  OperatorConfig config;
  config.policy = TargetPolicy::kNamed;
  config.named_id = 3;  // the 50 x 50 mm plate at (0.6, -0.2)
  plants::PartPoses parts = Scene();
  // A box (80 x 60 x 20 mm) lying on the plate (100 x 100 x 5 mm), 12 mm off its centre.
  parts.push_back({4, "box", Eigen::Isometry3d(Eigen::Translation3d(0.612, -0.2, 0.005))});
  RandomGenerator rng(8);
  for (int i = 0; i < 50; ++i) {
    const TouchSample t = OperatorModel(config, Meshes()).Touch(parts, &rng);
    ASSERT_TRUE(t.ok) << t.reason;
    const bool under_box = t.p_R_intended.x() > 0.572 && t.p_R_intended.x() < 0.652 &&
                           t.p_R_intended.y() > -0.23 && t.p_R_intended.y() < -0.17;
    EXPECT_FALSE(under_box) << t.p_R_intended.transpose();
  }
  // Covered everywhere: no touch, and the reason says so.
  parts.push_back({5, "plate", Eigen::Isometry3d(Eigen::Translation3d(0.6, -0.2, 0.04))});
  config.named_id = 3;
  const TouchSample none = OperatorModel(config, Meshes()).Touch(parts, &rng);
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.reason.find("covered"), std::string::npos) << none.reason;
}

TEST(OperatorModelTest, TouchPointsFollowTheConfiguredErrorDistribution) {
  // Placement: 3 mm per tangent axis, no tracker noise. The pen's reported point, mapped to R,
  // minus the intended point must have zero mean, sigma 3 mm in x and y, nothing in z.
  OperatorConfig config;
  config.placement_sigma_m = 0.003;
  config.tracker_sigma_m = 0.0;
  config.tracker_sigma_per_m = 0.0;
  config.X_RP = Eigen::Isometry3d(Eigen::Translation3d(1.0, 2.0, 0.5) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  const OperatorModel model(config, Meshes());
  RandomGenerator rng(11);
  const int n = 2000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const TouchSample t = model.Touch(Scene(), &rng);
    ASSERT_TRUE(t.ok);
    const Eigen::Vector3d e = config.X_RP * t.X_PT.translation() - t.p_R_intended;
    sum += e;
    sum2 += e.cwiseProduct(e);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d sd = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
  // Standard error of the mean: 3 mm / sqrt(2000) = 0.07 mm; of sigma: ~1.6%.
  EXPECT_LT(mean.head<2>().cwiseAbs().maxCoeff(), 0.0003);
  EXPECT_NEAR(sd.x(), 0.003, 0.0003);
  EXPECT_NEAR(sd.y(), 0.003, 0.0003);
  EXPECT_LT(sd.z(), 1e-9);

  // Tracker: sigma = 1 mm + 2 cm/m * distance from the sweet spot; no placement error.
  config.placement_sigma_m = 0.0;
  config.tracker_sigma_m = 0.001;
  config.tracker_sigma_per_m = 0.02;
  config.sweet_spot_P = config.X_RP.inverse() * Eigen::Vector3d(0.7, 0.1, 0.05);  // at part 2's top
  const OperatorModel tracker(config, Meshes());
  double sq = 0.0, expected = 0.0;
  for (int i = 0; i < n; ++i) {
    const TouchSample t = tracker.Touch(Scene(), &rng);
    sq += (config.X_RP * t.X_PT.translation() - t.p_R_touched).squaredNorm() / 3.0;
    expected += t.tracker_sigma_m * t.tracker_sigma_m;
    EXPECT_LT(t.tracker_sigma_m, 0.001 + 0.02 * 0.06);
  }
  EXPECT_NEAR(std::sqrt(sq / n), std::sqrt(expected / n), 0.05 * std::sqrt(expected / n));
  // Far from the sweet spot the error grows.
  EXPECT_NEAR(tracker.TrackerSigma(config.sweet_spot_P + Eigen::Vector3d(1.0, 0, 0)), 0.021, 1e-12);
}

TEST(OperatorModelTest, PartsBetweenPenAndStationsOccludeTheTracking) {
  OperatorConfig config;
  config.policy = TargetPolicy::kNamed;
  config.named_id = 2;
  config.tracker_sigma_per_m = 0.0;
  config.stations_P = {Eigen::Vector3d(0.7, 0.1, 2.0)};  // straight above part 2 (X_RP = identity)
  plants::PartPoses parts = Scene();
  RandomGenerator rng(4);
  TouchSample free = OperatorModel(config, Meshes()).Touch(parts, &rng);
  ASSERT_TRUE(free.ok) << free.reason;
  EXPECT_EQ(free.occluded_stations, 0);
  EXPECT_DOUBLE_EQ(free.tracker_sigma_m, config.tracker_sigma_m);
  // A plate held 0.3 m above part 2 blocks the only station: tracking lost.
  parts.push_back({4, "plate", Eigen::Isometry3d(Eigen::Translation3d(0.7, 0.1, 0.35))});
  const TouchSample blocked = OperatorModel(config, Meshes()).Touch(parts, &rng);
  EXPECT_FALSE(blocked.ok);
  EXPECT_NE(blocked.reason.find("occluded from all 1 lighthouse stations"), std::string::npos) << blocked.reason;
  // A second station off to the side still sees it: larger error.
  config.stations_P.push_back(Eigen::Vector3d(-1.0, 0.1, 1.0));
  const TouchSample partial = OperatorModel(config, Meshes()).Touch(parts, &rng);
  ASSERT_TRUE(partial.ok) << partial.reason;
  EXPECT_EQ(partial.occluded_stations, 1);
  EXPECT_DOUBLE_EQ(partial.tracker_sigma_m, config.tracker_sigma_m * config.occluded_sigma_factor);
}

TEST(OperatorModelTest, BadConfigAndNoPartsAreReported) {
  OperatorConfig config;
  config.placement_sigma_m = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(OperatorModel(config, Meshes()), std::invalid_argument, "placement_sigma_m must be finite and >= 0");
  RandomGenerator rng(1);
  const TouchSample t = OperatorModel(OperatorConfig{}, Meshes()).Touch({}, &rng);
  EXPECT_FALSE(t.ok);
  EXPECT_EQ(t.reason, "no parts in the scene");
}

TEST(SimulatedOperatorTest, TouchesAfterReactionAndTouchTimeWithANewSequence) {
  OperatorConfig config;
  config.reaction_time_s = 0.5;
  config.touch_time_s = 1.0;
  SimulatedOperator op(config, Meshes(), 0.01, 7);
  PortHarness h(op);
  h.Fix(plants::port_names::kCheatPartPoses, Scene());
  h.Fix("touch_request", std::int64_t{1});
  h.SetTime(0.0);
  h.UnrestrictedUpdate();
  EXPECT_EQ(h.Eval<PenTouch>(pen_ports::kTouch).sequence, 0);
  EXPECT_FALSE(h.Eval<PenTracking>(pen_ports::kTrackingValid).valid);
  h.SetTime(1.49);
  h.UnrestrictedUpdate();
  EXPECT_EQ(h.Eval<PenTouch>(pen_ports::kTouch).sequence, 0);
  h.SetTime(1.5);
  h.UnrestrictedUpdate();
  const PenTouch first = h.Eval<PenTouch>(pen_ports::kTouch);
  EXPECT_EQ(first.sequence, 1);
  EXPECT_DOUBLE_EQ(first.time, 1.5);
  EXPECT_TRUE(h.Eval<PenTracking>(pen_ports::kTrackingValid).valid);
  EXPECT_TRUE(h.Eval<Eigen::Isometry3d>(pen_ports::kXPT).isApprox(first.X_PT));
  EXPECT_EQ(h.Eval<TouchSample>("cheat_touch").part_id, 2);
  // No new request: no new touch.
  h.SetTime(5.0);
  h.UnrestrictedUpdate();
  EXPECT_EQ(h.Eval<PenTouch>(pen_ports::kTouch).sequence, 1);
  h.Fix("touch_request", std::int64_t{2});
  h.UnrestrictedUpdate();
  h.SetTime(6.5);
  h.UnrestrictedUpdate();
  EXPECT_EQ(h.Eval<PenTouch>(pen_ports::kTouch).sequence, 2);
  // An empty scene: tracking_valid says why, the sequence stays.
  h.Fix(plants::port_names::kCheatPartPoses, plants::PartPoses{});
  h.Fix("touch_request", std::int64_t{3});
  h.UnrestrictedUpdate();
  h.SetTime(8.0);
  h.UnrestrictedUpdate();
  EXPECT_EQ(h.Eval<PenTouch>(pen_ports::kTouch).sequence, 2);
  const PenTracking tracking = h.Eval<PenTracking>(pen_ports::kTrackingValid);
  EXPECT_FALSE(tracking.valid);
  EXPECT_NE(tracking.reason.find("no parts in the scene"), std::string::npos) << tracking.reason;
}

TEST(SimulatedOperatorTest, SameSeedSameTouchDifferentSeedDifferentTouch) {
  SimulatedOperator a(OperatorConfig{}, Meshes(), 0.01, 5), b(OperatorConfig{}, Meshes(), 0.01, 5), c(OperatorConfig{}, Meshes(), 0.01, 6);
  const auto touch = [](const SimulatedOperator& op) {
    PortHarness h(op);
    h.Fix(plants::port_names::kCheatPartPoses, Scene());
    h.SetTime(0.0);
    h.UnrestrictedUpdate();  // open request input: one touch
    h.SetTime(2.5);
    h.UnrestrictedUpdate();
    return h.Eval<PenTouch>(pen_ports::kTouch);
  };
  EXPECT_EQ(touch(a).sequence, 1);
  EXPECT_TRUE(touch(a).X_PT.isApprox(touch(b).X_PT, 0.0));
  EXPECT_FALSE(touch(a).X_PT.isApprox(touch(c).X_PT, 1e-9));
}

TEST(OperatorModelTest, TouchesEveryCataloguePartOnAnUpFacingSurface) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  OperatorConfig config;
  const OperatorModel model(config, MeshesFromCatalogue(catalogue));
  config.policy = TargetPolicy::kNamed;
  RandomGenerator rng(2);
  for (const std::string& name : catalogue.names()) {
    const Eigen::Isometry3d X_RO(Eigen::Translation3d(0.6, 0.0, 0.1) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
    OperatorConfig named = config;
    named.named_type = name;
    const TouchSample t = OperatorModel(named, MeshesFromCatalogue(catalogue)).Touch({{1, name, X_RO}}, &rng);
    ASSERT_TRUE(t.ok) << name << ": " << t.reason;
    EXPECT_GE(t.n_R.z(), std::cos(config.max_tilt_rad) - 1e-9) << name;
    Eigen::AlignedBox3d box = catalogue.Get(name).visual_mesh.Bounds();
    box.extend(box.min() - Eigen::Vector3d::Constant(1e-9)).extend(box.max() + Eigen::Vector3d::Constant(1e-9));
    EXPECT_TRUE(box.contains(X_RO.inverse() * t.p_R_intended)) << name;
  }
  EXPECT_TRUE(model.HasMesh(catalogue.names().front()));
}

}  // namespace
}  // namespace tracepick::tracepen
