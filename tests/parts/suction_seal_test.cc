#include "tracepick/plants/bullet/suction_seal.h"

#include <random>

#include <gtest/gtest.h>

#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::plants {
namespace {

const double kL = 0.030, kM = 0.010, kS = 0.006;  // thesis 4.2.1 pad diameters

// Pad frame D in P: lip centre at `p_P`, pad axis +z_D along `axis_P` (towards the part).
Eigen::Isometry3d PadAt(const Eigen::Vector3d& p_P, const Eigen::Vector3d& axis_P) {
  Eigen::Isometry3d X_PD = Eigen::Isometry3d::Identity();
  X_PD.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis_P.normalized()).toRotationMatrix();
  X_PD.translation() = p_P;
  return X_PD;
}

Eigen::Isometry3d SomePose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.7, -0.2, 0.35);
  return X;
}

class SuctionSealTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { catalogue_ = new parts::PartCatalogue(parts::PartCatalogue::LoadDefault()); }
  static void TearDownTestSuite() { delete catalogue_; }
  static const TriangleMesh& Mesh(const std::string& name) { return catalogue_->Get(name).visual_mesh; }
  // Seal test with the part at SomePose() and the pad given in P.
  static SuctionSealResult Seal(const std::string& part, const Eigen::Isometry3d& X_PD, double diameter,
                                const SuctionSealParams& params = {}) {
    const Eigen::Isometry3d X_WP = SomePose();
    return TestSuctionSeal(Mesh(part), X_WP, X_WP * X_PD, diameter, params);
  }
  static Eigen::Vector3d HousingTop() {
    const Eigen::AlignedBox3d b = Mesh("housing").Bounds();
    return {b.center().x(), b.center().y(), b.max().z()};
  }
  static parts::PartCatalogue* catalogue_;
};
parts::PartCatalogue* SuctionSealTest::catalogue_ = nullptr;

TEST_F(SuctionSealTest, PadLSealsCentredOnTheHousingTop) {
  const SuctionSealResult r = Seal("housing", PadAt(HousingTop(), -Eigen::Vector3d::UnitZ()), kL);
  EXPECT_TRUE(r.sealed) << r.reason;
  EXPECT_EQ(r.reason, "sealed");
  EXPECT_LT(r.max_gap, 1e-9);
  EXPECT_LT(r.axis_angle, 1e-6);
  EXPECT_LT((r.contact_point_W - SomePose() * HousingTop()).norm(), 1e-9);
  EXPECT_LT((r.surface_normal_W - SomePose().linear() * Eigen::Vector3d::UnitZ()).norm(), 1e-6);
  // Lip 4 mm above the surface (approaching) or pressed 1.5 mm in: still the same flat contact.
  EXPECT_TRUE(Seal("housing", PadAt(HousingTop() + Eigen::Vector3d(0, 0, 0.004), -Eigen::Vector3d::UnitZ()), kL).sealed);
  EXPECT_TRUE(Seal("housing", PadAt(HousingTop() - Eigen::Vector3d(0, 0, 0.0015), -Eigen::Vector3d::UnitZ()), kL).sealed);
  // Beyond search_distance there is nothing to seal on.
  const SuctionSealResult far = Seal("housing", PadAt(HousingTop() + Eigen::Vector3d(0, 0, 0.011), -Eigen::Vector3d::UnitZ()), kL);
  EXPECT_FALSE(far.sealed);
  EXPECT_NE(far.reason.find("rim sample 1 of 72 finds no surface within 10.00 mm"), std::string::npos) << far.reason;
}

TEST_F(SuctionSealTest, FailsNearAnEdgeWithTheRimOffThePart) {
  // The top is 40 mm wide: a 30 mm pad 6 mm from the centre line reaches 1 mm past the edge.
  const SuctionSealResult r =
      Seal("housing", PadAt(HousingTop() + Eigen::Vector3d(0, 0.006, 0), -Eigen::Vector3d::UnitZ()), kL);
  EXPECT_FALSE(r.sealed);
  EXPECT_NE(r.reason.find("finds no surface"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("rim off the part"), std::string::npos) << r.reason;
  EXPECT_TRUE(std::isinf(r.max_gap));
  // 4 mm from the centre line the rim stays 1 mm inside: seals.
  EXPECT_TRUE(Seal("housing", PadAt(HousingTop() + Eigen::Vector3d(0, 0.004, 0), -Eigen::Vector3d::UnitZ()), kL).sealed);
  // Centred on the top's edge (half the rim over the side wall).
  const Eigen::Vector3d edge(HousingTop().x(), Mesh("housing").Bounds().max().y(), HousingTop().z());
  EXPECT_FALSE(Seal("housing", PadAt(edge, -Eigen::Vector3d::UnitZ()), kM).sealed);
}

TEST_F(SuctionSealTest, FailsOnAFaceTilted40Degrees) {
  // Tilting the pad by 40 deg about P's x axis = a face tilted 40 deg under a vertical pad.
  const Eigen::Vector3d tilted = Eigen::AngleAxisd(40.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()) * -Eigen::Vector3d::UnitZ();
  const SuctionSealResult m = Seal("housing", PadAt(HousingTop(), tilted), kM);
  EXPECT_FALSE(m.sealed);
  EXPECT_NE(m.reason.find("pad axis is 40.0 deg from the surface normal (max_axis_angle 30.0 deg)"), std::string::npos)
      << m.reason;
  EXPECT_LT(m.max_gap, 1e-9);  // the rim lies on the (tilted) plane: only the angle fails
  EXPECT_NEAR(m.axis_angle, 40.0 * M_PI / 180.0, 1e-6);
  // Pad L: its rim spans +-12.6 mm along the axis, so part of it finds no surface at all.
  EXPECT_FALSE(Seal("housing", PadAt(HousingTop(), tilted), kL).sealed);
  // 20 deg is within the 30 deg cone.
  const Eigen::Vector3d mild = Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()) * -Eigen::Vector3d::UnitZ();
  const SuctionSealResult ok = Seal("housing", PadAt(HousingTop(), mild), kM);
  EXPECT_TRUE(ok.sealed) << ok.reason;
  EXPECT_NEAR(ok.axis_angle, 20.0 * M_PI / 180.0, 1e-6);
}

TEST_F(SuctionSealTest, FailsOnTheGearwheelTeeth) {
  // Radially onto the tip of tooth 0 (on P's +x axis: the gear's frame keeps its CAD axes).
  const Eigen::Vector3d tip(0.065, 0, 0);
  const SuctionSealResult l = Seal("gearwheel", PadAt(tip, -Eigen::Vector3d::UnitX()), kL);
  EXPECT_FALSE(l.sealed);  // 30 mm pad on a 25 mm face width
  EXPECT_NE(l.reason.find("finds no surface"), std::string::npos) << l.reason;
  // Pad M fits the face width but its rim dips into the tooth gaps (5.6 mm deep).
  const SuctionSealResult m = Seal("gearwheel", PadAt(tip, -Eigen::Vector3d::UnitX()), kM);
  EXPECT_FALSE(m.sealed);
  EXPECT_NE(m.reason.find("off the best-fit surface plane"), std::string::npos) << m.reason;
  EXPECT_GT(m.max_gap, 0.002);
  // On the flat face with the rim over the teeth (pad L centred at r = 55 mm reaches r = 70 mm).
  const double top = Mesh("gearwheel").Bounds().max().z();
  EXPECT_FALSE(Seal("gearwheel", PadAt({0.055, 0, top}, -Eigen::Vector3d::UnitZ()), kL).sealed);
  // Pad M at r = 57 mm: its rim crosses the root circle (59.4 mm) into the tooth gaps.
  const SuctionSealResult gaps = Seal("gearwheel", PadAt({0.0, 0.057, top}, -Eigen::Vector3d::UnitZ()), kM);
  EXPECT_FALSE(gaps.sealed) << gaps.reason;
}

TEST_F(SuctionSealTest, SealsOnTheGearwheelFaceBetweenBoreAndTeeth) {
  const double top = Mesh("gearwheel").Bounds().max().z();
  // The flat ring spans r = 15 mm (bore) to 59.4 mm (root circle).
  for (double d : {kS, kM, kL}) {
    SCOPED_TRACE(d);
    const SuctionSealResult r = Seal("gearwheel", PadAt({0.0, -0.037, top}, -Eigen::Vector3d::UnitZ()), d);
    EXPECT_TRUE(r.sealed) << r.reason;
  }
  // The bottom face too (pad from below).
  const double bottom = Mesh("gearwheel").Bounds().min().z();
  EXPECT_TRUE(Seal("gearwheel", PadAt({0.03, 0.0, bottom}, Eigen::Vector3d::UnitZ()), kM).sealed);
  // Over the bore's edge: half the rim falls into the hole.
  EXPECT_FALSE(Seal("gearwheel", PadAt({0.015, 0.0, top}, -Eigen::Vector3d::UnitZ()), kM).sealed);
  // Support gearwheel (bore 10 mm, root 51.5 mm radius): pad L at r = 30 mm.
  const double thin = Mesh("support_gearwheel").Bounds().max().z();
  EXPECT_TRUE(Seal("support_gearwheel", PadAt({-0.03, 0.0, thin}, -Eigen::Vector3d::UnitZ()), kL).sealed);
}

TEST_F(SuctionSealTest, MotorEndFaceFitsPadMButNotPadL) {
  const double back = Mesh("motor").Bounds().min().z();  // the Ø28 body's end face
  EXPECT_TRUE(Seal("motor", PadAt({0, 0, back}, Eigen::Vector3d::UnitZ()), kM).sealed);
  EXPECT_FALSE(Seal("motor", PadAt({0, 0, back}, Eigen::Vector3d::UnitZ()), kL).sealed);
  // The cylindrical side of the body is curved across the rim: pad M sags 0.9 mm there (r = 14 mm),
  // within the 2 mm gap; pad L cannot fit at all.
  const SuctionSealResult side = Seal("motor", PadAt({0.014, 0, -0.008}, -Eigen::Vector3d::UnitX()), kM);
  EXPECT_TRUE(side.sealed) << side.reason;
  EXPECT_NEAR(side.max_gap, 0.0, 0.0012);
}

TEST_F(SuctionSealTest, ResultIsIndependentOfThePartPose) {
  const Eigen::Isometry3d X_PD = PadAt(HousingTop() + Eigen::Vector3d(0.01, 0.003, 0.001),
                                       Eigen::Vector3d(0.1, -0.2, -1.0));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const TriangleMesh& mesh = Mesh("housing");
  const SuctionSealResult ref = TestSuctionSeal(mesh, Eigen::Isometry3d::Identity(), X_PD, kL);
  ASSERT_TRUE(ref.sealed) << ref.reason;
  const SuctionSealResult ref_fail = TestSuctionSeal(mesh, Eigen::Isometry3d::Identity(), X_PD, 0.041);
  ASSERT_FALSE(ref_fail.sealed);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    X_WP.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 2.0;
    const SuctionSealResult r = TestSuctionSeal(mesh, X_WP, X_WP * X_PD, kL);
    EXPECT_EQ(r.sealed, ref.sealed);
    EXPECT_EQ(r.reason, ref.reason);
    EXPECT_NEAR(r.max_gap, ref.max_gap, 1e-9);
    EXPECT_NEAR(r.axis_angle, ref.axis_angle, 1e-9);
    EXPECT_LT((r.contact_point_W - X_WP * ref.contact_point_W).norm(), 1e-9);
    EXPECT_LT((r.surface_normal_W - X_WP.linear() * ref.surface_normal_W).norm(), 1e-9);
    EXPECT_EQ(TestSuctionSeal(mesh, X_WP, X_WP * X_PD, 0.041).reason, ref_fail.reason);
  }
}

TEST_F(SuctionSealTest, UsesThePlantPadSizes) {
  EXPECT_DOUBLE_EQ(PadDiameter(PadSize::kLarge), kL);
  EXPECT_DOUBLE_EQ(PadDiameter(PadSize::kMedium), kM);
  EXPECT_DOUBLE_EQ(PadDiameter(PadSize::kSmall), kS);
}

TEST_F(SuctionSealTest, BadInput) {
  const Eigen::Isometry3d X_PD = PadAt(HousingTop(), -Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  TRACEPICK_EXPECT_THROWS_MESSAGE(TestSuctionSeal(Mesh("housing"), I, X_PD, 0.0), std::invalid_argument,
                                  "pad_diameter must be finite and > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TestSuctionSeal(Mesh("housing"), I, X_PD, NAN), std::invalid_argument, "pad_diameter");
  SuctionSealParams p;
  p.rim_samples = 2;
  TRACEPICK_EXPECT_THROWS_MESSAGE(TestSuctionSeal(Mesh("housing"), I, X_PD, kL, p), std::invalid_argument,
                                  "rim_samples must be >= 3, got 2");
  p = {};
  p.max_rim_gap = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(TestSuctionSeal(Mesh("housing"), I, X_PD, kL, p), std::invalid_argument, "max_rim_gap");
  Eigen::Isometry3d nan_pose = X_PD;
  nan_pose.translation().x() = NAN;
  TRACEPICK_EXPECT_THROWS_MESSAGE(TestSuctionSeal(Mesh("housing"), I, nan_pose, kL), std::invalid_argument, "not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TestSuctionSeal(TriangleMesh{}, I, X_PD, kL), std::invalid_argument, "no triangles");
}

}  // namespace
}  // namespace tracepick::plants
