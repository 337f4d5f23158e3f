#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/perception/labels/grasp_rectangle.h"
#include "tracepick/perception/labels/label_maps.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(GraspRectangleTest, FromContactPointsGivesCentreAngleWidth) {
  const auto r = GraspRectangle::FromContactPoints({10, 20}, {40, 60}, 8.0);
  EXPECT_DOUBLE_EQ(r.center.x(), 25.0);
  EXPECT_DOUBLE_EQ(r.center.y(), 40.0);
  EXPECT_DOUBLE_EQ(r.width, 50.0);
  EXPECT_DOUBLE_EQ(r.height, 8.0);
  EXPECT_DOUBLE_EQ(r.theta, std::atan(40.0 / 30.0));  // eq. 3.4: arctan of the slope
  // The same grasp from the other side has the same angle (modulo pi).
  const auto back = GraspRectangle::FromContactPoints({40, 60}, {10, 20}, 8.0);
  EXPECT_NEAR(back.theta, r.theta, 1e-12);
  // A vertical line (infinite slope) wraps to -pi/2.
  EXPECT_DOUBLE_EQ(GraspRectangle::FromContactPoints({5, 0}, {5, 10}, 2).theta, -kPi / 2);
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspRectangle::FromContactPoints({1, 1}, {1, 1}, 2),
                                  std::invalid_argument, "two distinct points");
}

// Corners against thesis eq. 3.5 (positive slope, P1) and eq. 3.6 (negative slope, P2).
TEST(GraspRectangleTest, CornersMatchThesisEquations) {
  const double d = 5.0;  // half the rectangle side (thesis d)
  {
    const Eigen::Vector2d L1(100, 100), L2(140, 130);  // positive slope
    const auto r = GraspRectangle::FromContactPoints(L1, L2, 2 * d);
    const double t = std::atan((L2.y() - L1.y()) / (L2.x() - L1.x()));
    // Eq. 3.5: x = x_i + j d sin(theta), y = y_i + k d cos(theta), (j, k) = (1, -1) / (-1, 1).
    const Eigen::Vector2d e1(L1.x() + d * std::sin(t), L1.y() - d * std::cos(t));
    const Eigen::Vector2d e2(L1.x() - d * std::sin(t), L1.y() + d * std::cos(t));
    const Eigen::Vector2d e3(L2.x() + d * std::sin(t), L2.y() - d * std::cos(t));
    const Eigen::Vector2d e4(L2.x() - d * std::sin(t), L2.y() + d * std::cos(t));
    const auto c = r.Corners();
    EXPECT_TRUE(c[0].isApprox(e1, 1e-12)) << c[0].transpose();
    EXPECT_TRUE(c[1].isApprox(e2, 1e-12)) << c[1].transpose();
    EXPECT_TRUE(c[2].isApprox(e4, 1e-12)) << c[2].transpose();
    EXPECT_TRUE(c[3].isApprox(e3, 1e-12)) << c[3].transpose();
  }
  {
    const Eigen::Vector2d L3(100, 100), L4(130, 60);  // negative slope
    const auto r = GraspRectangle::FromContactPoints(L3, L4, 2 * d);
    const double t = std::atan((L4.y() - L3.y()) / (L4.x() - L3.x()));
    ASSERT_LT(t, 0.0);
    // Eq. 3.6: x = x_i + j d cos(pi/2 - |theta|), y = y_i + j d sin(pi/2 - |theta|), j = -1 / 1.
    const double cx = d * std::cos(kPi / 2 - std::abs(t)), sy = d * std::sin(kPi / 2 - std::abs(t));
    const Eigen::Vector2d e5(L3.x() - cx, L3.y() - sy), e6(L3.x() + cx, L3.y() + sy);
    const Eigen::Vector2d e7(L4.x() - cx, L4.y() - sy), e8(L4.x() + cx, L4.y() + sy);
    const auto c = r.Corners();
    // The corner set is the same rectangle.
    for (const Eigen::Vector2d& e : {e5, e6, e7, e8}) {
      bool found = false;
      for (const auto& k : c) found = found || k.isApprox(e, 1e-9);
      EXPECT_TRUE(found) << "thesis corner " << e.transpose() << " missing";
    }
  }
}

TEST(GraspRectangleTest, CornersAreCounterClockwiseOnScreenFromP1) {
  const auto r = GraspRectangle::FromContactPoints({0, 0}, {10, 0}, 4);
  const auto c = r.Corners();
  // theta = 0: upper-left, lower-left, lower-right, upper-right (v down).
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector2d(0, -2)));
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector2d(0, 2)));
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector2d(10, 2)));
  EXPECT_TRUE(c[3].isApprox(Eigen::Vector2d(10, -2)));
}

TEST(GraspRectangleTest, IoUIsExactOnKnownCases) {
  const auto a = GraspRectangle::FromContactPoints({0, 0}, {10, 0}, 4);
  EXPECT_DOUBLE_EQ(a.IoU(a), 1.0);
  const auto far = GraspRectangle::FromContactPoints({100, 0}, {110, 0}, 4);
  EXPECT_DOUBLE_EQ(a.IoU(far), 0.0);
  // Shifted by half its width: intersection A/2, union 3A/2.
  const auto half = GraspRectangle::FromContactPoints({5, 0}, {15, 0}, 4);
  EXPECT_NEAR(a.IoU(half), 1.0 / 3.0, 1e-12);
  // The same rectangle described from the other contact point.
  const auto flipped = GraspRectangle::FromContactPoints({10, 0}, {0, 0}, 4);
  EXPECT_NEAR(a.IoU(flipped), 1.0, 1e-12);
  // A square turned by 90 deg about its centre is itself.
  const auto sq = GraspRectangle::FromContactPoints({0, 0}, {4, 0}, 4);
  GraspRectangle sq90 = sq;
  sq90.theta = WrapGraspAngle(sq.theta + kPi / 2);
  EXPECT_NEAR(sq.IoU(sq90), 1.0, 1e-12);
  // Cross of a 10x4 bar and its 90 deg turn: intersection 16, union 64.
  GraspRectangle cross = a;
  cross.theta = WrapGraspAngle(a.theta + kPi / 2);
  EXPECT_NEAR(a.IoU(cross), 16.0 / 64.0, 1e-12);
}

TEST(GraspRectangleTest, AngleWrapAndDifference) {
  EXPECT_DOUBLE_EQ(WrapGraspAngle(0.3), 0.3);
  EXPECT_DOUBLE_EQ(WrapGraspAngle(kPi / 2), -kPi / 2);  // [-pi/2, pi/2)
  EXPECT_DOUBLE_EQ(WrapGraspAngle(-kPi / 2), -kPi / 2);
  EXPECT_NEAR(WrapGraspAngle(0.3 + kPi), 0.3, 1e-12);
  EXPECT_NEAR(WrapGraspAngle(0.3 - 3 * kPi), 0.3, 1e-12);
  GraspRectangle a, b;
  a.theta = kPi / 2 - 0.05;
  b.theta = -kPi / 2 + 0.05;
  EXPECT_NEAR(a.AngleDifference(b), 0.1, 1e-12);  // close across the wrap
  a.theta = 0.0;
  b.theta = -kPi / 2;
  EXPECT_NEAR(a.AngleDifference(b), kPi / 2, 1e-12);
  TRACEPICK_EXPECT_THROWS_MESSAGE(WrapGraspAngle(NAN), std::invalid_argument, "not finite");
}

TEST(LabelMapsTest, AngleEncodingRoundTripsIncludingTheWrap) {
  for (double t = -kPi / 2; t < kPi / 2; t += 0.01) {
    EXPECT_NEAR(DecodeGraspAngle(std::sin(2 * t), std::cos(2 * t)), t, 1e-9) << t;
    // A flip gives -theta: sin 2 theta changes sign, cos 2 theta does not.
    const double flipped = DecodeGraspAngle(-std::sin(2 * t), std::cos(2 * t));
    EXPECT_NEAR(flipped, WrapGraspAngle(-t), 1e-9) << t;
  }
  // +-90 deg encode alike (sin 2 theta = 0, cos 2 theta = -1) and decode to -pi/2.
  EXPECT_DOUBLE_EQ(DecodeGraspAngle(std::sin(kPi), std::cos(kPi)), -kPi / 2);
  EXPECT_DOUBLE_EQ(DecodeGraspAngle(std::sin(-kPi), std::cos(-kPi)), -kPi / 2);
}

TEST(LabelMapsTest, SuctionDiscSizesPerGroup) {
  const SuctionDiscDiameters thesis;
  EXPECT_EQ(thesis.For(LabelKind::kSuctionL), 15.0);
  EXPECT_EQ(thesis.For(LabelKind::kSuctionM), 20.0);
  EXPECT_EQ(thesis.For(LabelKind::kSuctionS), 15.0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(thesis.For(LabelKind::kGraspO), std::invalid_argument,
                                  "'graspO' is a grasp label");
  // Thesis: 20 px = 6 mm, i.e. 0.3 mm / px, e.g. fx = 300 px at z = 0.09 m.
  const auto fromPads = SuctionDiscDiameters::FromPadDiameters(0.0045, 0.006, 0.0045, 0.09, 300);
  EXPECT_NEAR(fromPads.suction_m_px, 20.0, 1e-9);
  EXPECT_NEAR(fromPads.suction_l_px, 15.0, 1e-9);
  TRACEPICK_EXPECT_THROWS_MESSAGE(SuctionDiscDiameters::FromPadDiameters(0.01, 0.01, 0.01, 0, 300),
                                  std::invalid_argument, "depth_m = 0");

  // A 20 px disc at the centre: pixels within radius 10.
  const FloatImage img =
      RenderSuctionLabel(41, 41, {SuctionDisc({20, 20}, LabelKind::kSuctionM, thesis)});
  int count = 0;
  for (int v = 0; v < 41; ++v)
    for (int u = 0; u < 41; ++u) {
      const bool inside = (u - 20) * (u - 20) + (v - 20) * (v - 20) <= 100;
      EXPECT_EQ(img(v, u), inside ? 1.0f : 0.0f);
      count += inside;
    }
  EXPECT_EQ(count, 317);  // lattice points in a radius-10 disc
  // Cut at the border, no crash.
  const FloatImage edge = RenderSuctionLabel(10, 10, {LabelDisc(0, 0, 3)});
  EXPECT_EQ(edge(0, 0), 1.0f);
  EXPECT_EQ(edge(3, 0), 1.0f);
  EXPECT_EQ(edge(3, 3), 0.0f);
  TRACEPICK_EXPECT_THROWS_MESSAGE(RenderSuctionLabel(10, 10, {LabelDisc(0, 0, -1)}),
                                  std::invalid_argument, "disc 0");
}

TEST(LabelMapsTest, GraspMapsFillTheRectangleWithItsAngle) {
  GraspLabelConfig config;
  config.max_width_px = 40.0;
  const auto r = GraspRectangle::FromContactPoints({10, 20}, {30, 20}, 6);  // theta = 0
  const auto m = RenderGraspLabels(40, 40, {r}, config);
  EXPECT_EQ(m.quality(20, 20), 1.0f);
  EXPECT_EQ(m.quality(23, 10), 1.0f);   // corner (boundary included)
  EXPECT_EQ(m.quality(24, 20), 0.0f);   // outside across
  EXPECT_EQ(m.quality(20, 31), 0.0f);   // outside along
  EXPECT_EQ(m.sin2(20, 20), 0.0f);
  EXPECT_EQ(m.cos2(20, 20), 1.0f);
  EXPECT_FLOAT_EQ(m.width(20, 20), 0.5f);  // 20 / 40
  EXPECT_EQ(m.cos2(0, 0), 0.0f);         // 0 outside
  EXPECT_EQ((m.quality.array() > 0).count(), 21 * 7);

  const auto diag = GraspRectangle::FromContactPoints({10, 10}, {30, 30}, 6);  // 45 deg
  const auto d = RenderGraspLabels(40, 40, {diag}, config);
  EXPECT_FLOAT_EQ(d.sin2(20, 20), 1.0f);
  EXPECT_NEAR(d.cos2(20, 20), 0.0f, 1e-6);

  config.center_third_only = true;
  const auto third = RenderGraspLabels(40, 40, {r}, config);
  EXPECT_EQ(third.quality(20, 20), 1.0f);
  EXPECT_EQ(third.quality(20, 12), 0.0f);  // outer thirds are not graspable centres
}

}  // namespace
}  // namespace tracepick::perception
