// The `pen` and `analytic` grasp proposers (issue #8 baselines) on synthetic depth images: boxes,
// cylinders and a step seen from above by the D435i's nominal 640 x 480 intrinsics.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/grasp_candidates.h"
#include "tracepick/perception/labels/grasp_rectangle.h"
#include "tracepick/perception/proposers/analytic_grasp_proposer.h"
#include "tracepick/perception/proposers/pen_grasp_proposer.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::perception {
namespace {

using systems::testing::PortHarness;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTop = 0.45;  // camera height above the touched face (m)

// A tiny ray caster in the camera frame C (z down to the floor). Shapes stand on the floor.
struct Box {
  Eigen::Vector2d centre;  // lateral (x, y) in C
  double length, width, height;  // along the box's x, y (turned by yaw about z), and up
  double yaw{0.0};
};
struct UprightCylinder {
  Eigen::Vector2d centre;
  double radius, height;
};
struct LyingCylinder {  // axis along C's x
  Eigen::Vector2d centre;
  double radius, length;
};
struct Scene {
  double floor = kTop + 0.025;
  std::vector<Box> boxes;
  std::vector<UprightCylinder> uprights;
  std::vector<LyingCylinder> lying;
  // A step: x < step_x is raised by step_height above the floor (infinite slab).
  std::optional<double> step_x;
  double step_height{0.0};
};

// Depth t along the ray (x', y', 1) to box b, or inf.
double HitBox(const Box& b, const Eigen::Vector3d& ray, double floor) {
  const Eigen::Rotation2Dd to_box(-b.yaw);
  const Eigen::Vector2d o = to_box * (-b.centre);
  const Eigen::Vector2d d = to_box * ray.head<2>();
  double t0 = floor - b.height;
  double t1 = floor;
  const double half[2] = {b.length / 2, b.width / 2};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d(k)) < 1e-15) {
      if (std::abs(o(k)) > half[k]) return kInf;
      continue;
    }
    double a = (-half[k] - o(k)) / d(k);
    double c = (half[k] - o(k)) / d(k);
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  return t0 <= t1 ? t0 : kInf;
}

double HitUpright(const UprightCylinder& c, const Eigen::Vector3d& ray, double floor) {
  const double top = floor - c.height;
  if ((top * ray.head<2>() - c.centre).norm() <= c.radius) return top;
  // Side wall: |t d - c| = r.
  const Eigen::Vector2d d = ray.head<2>();
  const double A = d.squaredNorm();
  const double B = -2.0 * d.dot(c.centre);
  const double C = c.centre.squaredNorm() - c.radius * c.radius;
  const double disc = B * B - 4 * A * C;
  if (A < 1e-15 || disc < 0) return kInf;
  const double t = (-B - std::sqrt(disc)) / (2 * A);
  return t >= top && t <= floor ? t : kInf;
}

double HitLying(const LyingCylinder& c, const Eigen::Vector3d& ray, double floor) {
  const double zc = floor - c.radius;
  const double yc = c.centre.y();
  const double A = ray.y() * ray.y() + 1.0;
  const double B = -2.0 * (ray.y() * yc + zc);
  const double C = yc * yc + zc * zc - c.radius * c.radius;
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return kInf;
  const double t = (-B - std::sqrt(disc)) / (2 * A);
  return std::abs(t * ray.x() - c.centre.x()) <= c.length / 2 ? t : kInf;
}

DepthImage Render(const Scene& scene, const CameraIntrinsics& K) {
  DepthImage depth(K.width(), K.height());
  for (int v = 0; v < K.height(); ++v) {
    for (int u = 0; u < K.width(); ++u) {
      const Eigen::Vector3d ray = K.RayAtUnitDepth(u, v);
      double t = scene.floor;
      if (scene.step_x && t * ray.x() < *scene.step_x) t = scene.floor - scene.step_height;
      for (const Box& b : scene.boxes) t = std::min(t, HitBox(b, ray, scene.floor));
      for (const UprightCylinder& c : scene.uprights) t = std::min(t, HitUpright(c, ray, scene.floor));
      for (const LyingCylinder& c : scene.lying) t = std::min(t, HitLying(c, ray, scene.floor));
      depth.set(u, v, static_cast<float>(t));
    }
  }
  return depth;
}

const CameraIntrinsics& K() {
  static const CameraIntrinsics k = CameraIntrinsics::RealSenseD435iDepth640x480();
  return k;
}

// Pixel of the lateral point (x, y) at depth z, and back.
Eigen::Vector2d PixelOf(double x, double y, double z) {
  return Eigen::Vector2d(K().fx() * x / z + K().cx(), K().fy() * y / z + K().cy());
}
Eigen::Vector2d LateralOf(double u, double v, double z) {
  return Eigen::Vector2d((u - K().cx()) / K().fx() * z, (v - K().cy()) / K().fy() * z);
}
double Px(double metres, double z) { return metres * K().fx() / z; }

// A box standing on the floor with its top at kTop.
Scene BoxScene(double length, double width, double height, double yaw = 0.0) {
  Scene scene;
  scene.floor = kTop + height;
  scene.boxes.push_back(Box{Eigen::Vector2d::Zero(), length, width, height, yaw});
  return scene;
}

void ExpectWellFormed(const GraspCandidates& c, int top_k) {
  EXPECT_LE(static_cast<int>(c.suction.size()), top_k);
  EXPECT_LE(static_cast<int>(c.grasp.size()), top_k);
  for (size_t i = 0; i < c.suction.size(); ++i) {
    EXPECT_TRUE(c.suction[i].found);
    EXPECT_TRUE(std::isfinite(c.suction[i].u) && std::isfinite(c.suction[i].v));
    EXPECT_GE(c.suction[i].quality, 0.0);
    EXPECT_LE(c.suction[i].quality, 1.0);
    if (i > 0) {
      EXPECT_LE(c.suction[i].quality, c.suction[i - 1].quality) << "suction " << i;
    }
  }
  for (size_t i = 0; i < c.grasp.size(); ++i) {
    const GraspCandidate& g = c.grasp[i];
    EXPECT_TRUE(g.found);
    EXPECT_TRUE(std::isfinite(g.u) && std::isfinite(g.v) && std::isfinite(g.width_px));
    EXPECT_GE(g.theta, -kPi / 2);
    EXPECT_LT(g.theta, kPi / 2);
    EXPECT_GE(g.quality, 0.0);
    EXPECT_LE(g.quality, 1.0);
    if (i > 0) {
      EXPECT_LE(g.quality, c.grasp[i - 1].quality) << "grasp " << i;
    }
  }
}

double AngleBetween(double a, double b) {
  GraspRectangle ra;
  ra.theta = a;
  GraspRectangle rb;
  rb.theta = b;
  return ra.AngleDifference(rb);
}

// ------------------------------------------------------------------------------ analytic: suction

TEST(AnalyticProposerTest, SuctionLandsOnTheFlatTopAwayFromEdgesNearTheRoi) {
  const DepthImage depth = Render(BoxScene(0.080, 0.050, 0.030), K());
  // The pen touched 10 mm from the short edge: inside the 15 mm edge margin.
  const Eigen::Vector2d roi = PixelOf(0.030, 0.005, kTop);
  const AnalyticGraspProposerConfig config;
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), roi, config);
  ExpectWellFormed(c, config.top_k);
  ASSERT_FALSE(c.suction.empty());
  for (const SuctionCandidate& s : c.suction) {
    EXPECT_NEAR(depth(static_cast<int>(s.u), static_cast<int>(s.v)), kTop, 1e-4) << "on the top face";
    const Eigen::Vector2d p = LateralOf(s.u, s.v, kTop);
    // No pad lip over an edge: centre at least the margin (less a pixel) inside the 80 x 50 top.
    EXPECT_LE(std::abs(p.x()), 0.040 - config.edge_margin + 0.0012) << s.u << ", " << s.v;
    EXPECT_LE(std::abs(p.y()), 0.025 - config.edge_margin + 0.0012) << s.u << ", " << s.v;
  }
  const SuctionCandidate& best = c.suction[0];
  EXPECT_LT((LateralOf(best.u, best.v, kTop) - LateralOf(roi.x(), roi.y(), kTop)).norm(), 0.008);
  EXPECT_GT(best.quality, 0.6);  // flat and square to the ray; only the distance to the pen costs
}

TEST(AnalyticProposerTest, SuctionOnALyingCylinderPrefersTheRidgeAndScoresBelowAFlatFace) {
  Scene scene;
  scene.floor = kTop + 0.060;  // radius 30 mm: ridge at kTop
  scene.lying.push_back(LyingCylinder{Eigen::Vector2d::Zero(), 0.030, 0.120});
  const DepthImage depth = Render(scene, K());
  // Pen 15 mm off the ridge, where the surface tilts 30 deg.
  const Eigen::Vector2d roi = PixelOf(0.0, 0.015, kTop + 0.030 - std::sqrt(0.030 * 0.030 - 0.015 * 0.015));
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), roi, {});
  ExpectWellFormed(c, 5);
  ASSERT_FALSE(c.suction.empty());
  const Eigen::Vector2d best = LateralOf(c.suction[0].u, c.suction[0].v, kTop);
  EXPECT_LT(std::abs(best.y()), 0.010) << "towards the ridge (y = 0) from the pen's y = 15 mm";

  const DepthImage flat = Render(BoxScene(0.080, 0.050, 0.030), K());
  const GraspCandidates on_flat = ProposeAnalyticGrasps(flat, K(), PixelOf(0.0, 0.0, kTop), {});
  ASSERT_FALSE(on_flat.suction.empty());
  EXPECT_GT(on_flat.suction[0].quality, 0.95);
  EXPECT_LT(c.suction[0].quality, on_flat.suction[0].quality - 0.1);
}

// A 24 mm wide top leaves the 30 mm pad's centre nowhere 15 mm from both long edges: the 10 mm
// pad's search finds it a strip down the middle, at least its radius from the edges.
TEST(AnalyticProposerTest, SuctionFallsBackToTheSmallPadOnANarrowFace) {
  const DepthImage depth = Render(BoxScene(0.078, 0.024, 0.030), K());
  const Eigen::Vector2d roi = PixelOf(0.0, 0.0, kTop);
  AnalyticGraspProposerConfig config;
  config.small_pad_radius = 0.0;
  EXPECT_TRUE(ProposeAnalyticGrasps(depth, K(), roi, config).suction.empty());
  config = AnalyticGraspProposerConfig{};
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), roi, config);
  ExpectWellFormed(c, config.top_k);
  ASSERT_FALSE(c.suction.empty());
  for (const SuctionCandidate& s : c.suction) {
    EXPECT_NEAR(depth(static_cast<int>(s.u), static_cast<int>(s.v)), kTop, 1e-4) << "on the top face";
    EXPECT_LE(std::abs(LateralOf(s.u, s.v, kTop).y()), 0.012 - config.small_pad_radius + 0.0012) << s.u << ", " << s.v;
  }
}

TEST(AnalyticProposerTest, SuctionStaysOffAStepEdge) {
  Scene scene;
  scene.floor = kTop + 0.020;
  scene.step_x = 0.0;
  scene.step_height = 0.020;  // x < 0 is the upper face at kTop
  const DepthImage depth = Render(scene, K());
  const AnalyticGraspProposerConfig config;
  const Eigen::Vector2d roi = PixelOf(-0.005, 0.0, kTop);  // 5 mm from the step, upper side
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), roi, config);
  ExpectWellFormed(c, config.top_k);
  ASSERT_FALSE(c.suction.empty());
  for (const SuctionCandidate& s : c.suction) {
    const double z = depth(static_cast<int>(s.u), static_cast<int>(s.v));
    EXPECT_NEAR(z, kTop, 1e-4) << "on the face the pen touched";
    // Never with the pad lip over the step.
    EXPECT_LT(LateralOf(s.u, s.v, z).x(), -(config.edge_margin - 0.0012)) << s.u << ", " << s.v;
  }
  // A plane, however big, is no jaw grasp: the fingers have no room.
  for (const GraspCandidate& g : c.grasp) EXPECT_LT(g.quality, 0.05);
}

// ---------------------------------------------------------------------------------- analytic: jaw

TEST(AnalyticProposerTest, JawClosesAcrossTheShortSideOfABox) {
  for (const double yaw : {0.0, 30.0 * kPi / 180.0, -70.0 * kPi / 180.0}) {
    SCOPED_TRACE("yaw " + std::to_string(yaw));
    const DepthImage depth = Render(BoxScene(0.040, 0.020, 0.025, yaw), K());
    const AnalyticGraspProposerConfig config;
    const Eigen::Vector2d roi = PixelOf(0.008 * std::cos(yaw), 0.008 * std::sin(yaw), kTop);  // 8 mm off centre
    const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), roi, config);
    ExpectWellFormed(c, config.top_k);
    ASSERT_FALSE(c.grasp.empty());
    const GraspCandidate& g = c.grasp[0];
    // The short side is the box's y axis: closing direction (-sin yaw, cos yaw).
    const double expected = WrapGraspAngle(std::atan2(std::cos(yaw), -std::sin(yaw)));
    EXPECT_LT(AngleBetween(g.theta, expected), 3.0 * kPi / 180.0) << g.theta << " vs " << expected;
    EXPECT_NEAR(g.width_px, Px(0.020 + config.jaw_clearance, kTop), 2.0);
    const Eigen::Vector2d centre = PixelOf(0.0, 0.0, kTop);
    EXPECT_LT((Eigen::Vector2d(g.u, g.v) - centre).norm(), 1.5) << "the jaw centres on the part";
    EXPECT_GT(g.quality, 0.8);
  }
}

TEST(AnalyticProposerTest, JawCentresOnAnUprightCylinder) {
  Scene scene;
  scene.floor = kTop + 0.030;
  scene.uprights.push_back(UprightCylinder{Eigen::Vector2d(0.010, -0.005), 0.014, 0.030});  // motor-sized
  const DepthImage depth = Render(scene, K());
  const AnalyticGraspProposerConfig config;
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), PixelOf(0.014, -0.001, kTop), config);
  ExpectWellFormed(c, config.top_k);
  ASSERT_FALSE(c.grasp.empty());
  const GraspCandidate& g = c.grasp[0];
  EXPECT_LT((Eigen::Vector2d(g.u, g.v) - PixelOf(0.010, -0.005, kTop)).norm(), 1.5);
  EXPECT_NEAR(g.width_px, Px(0.028 + config.jaw_clearance, kTop), 2.0);
  EXPECT_GT(g.quality, 0.5);
  // A 28 mm face is too small for the 30 mm pad within the edge margin: only the 10 mm pad's
  // candidates, at least its radius inside the face.
  ASSERT_FALSE(c.suction.empty());
  for (const SuctionCandidate& s : c.suction) {
    EXPECT_LE((LateralOf(s.u, s.v, kTop) - Eigen::Vector2d(0.010, -0.005)).norm(), 0.014 - config.small_pad_radius + 0.0012);
  }
  AnalyticGraspProposerConfig large_only = config;
  large_only.small_pad_radius = 0.0;
  EXPECT_TRUE(ProposeAnalyticGrasps(depth, K(), PixelOf(0.014, -0.001, kTop), large_only).suction.empty());
}

TEST(AnalyticProposerTest, APartTooWideForTheJawGetsLowQuality) {
  const DepthImage depth = Render(BoxScene(0.070, 0.050, 0.025), K());
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), PixelOf(0.0, 0.0, kTop), {});
  ASSERT_FALSE(c.grasp.empty()) << "the best candidate is always reported";
  EXPECT_LT(c.grasp[0].quality, 0.05);
  EXPECT_GT(c.grasp[0].width_px, Px(0.050, kTop)) << "its true width, not capped at the opening";
  // A 36 mm wide box still fits the 40 mm jaw, with part of the clearance: lower but non-zero.
  const GraspCandidates tight = ProposeAnalyticGrasps(Render(BoxScene(0.070, 0.036, 0.025), K()), K(),
                                                      PixelOf(0.0, 0.0, kTop), {});
  ASSERT_FALSE(tight.grasp.empty());
  EXPECT_GT(tight.grasp[0].quality, 0.1);
  EXPECT_LT(tight.grasp[0].quality, 0.7);
}

TEST(AnalyticProposerTest, JawNeedsRoomForTheFingers) {
  // Two boxes 5 mm apart: the 10 mm fingers cannot go down between them.
  Scene scene = BoxScene(0.040, 0.020, 0.025);
  scene.boxes.push_back(Box{Eigen::Vector2d(0.0, 0.0175), 0.040, 0.010, 0.025});
  scene.boxes.push_back(Box{Eigen::Vector2d(0.0, -0.0175), 0.040, 0.010, 0.025});
  const GraspCandidates c = ProposeAnalyticGrasps(Render(scene, K()), K(), PixelOf(0.0, 0.0, kTop), {});
  ASSERT_FALSE(c.grasp.empty());
  // Across the short side is blocked; the best is much worse than for the free box (> 0.8).
  EXPECT_LT(c.grasp[0].quality, 0.3);
}

// --------------------------------------------------------------------------- analytic: bad data

TEST(AnalyticProposerTest, HolesAreHandled) {
  DepthImage depth = Render(BoxScene(0.080, 0.030, 0.025), K());
  std::mt19937 rng(7);
  std::bernoulli_distribution drop(0.05);
  for (int v = 0; v < depth.height(); ++v) {
    for (int u = 0; u < depth.width(); ++u) {
      if (drop(rng)) depth.set(u, v, 0.0f);
    }
  }
  const Eigen::Vector2d roi = PixelOf(0.0, 0.0, kTop);
  // The pen pixel itself is a hole too.
  depth.set(static_cast<int>(std::lround(roi.x())), static_cast<int>(std::lround(roi.y())), 0.0f);
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), roi, {});
  ExpectWellFormed(c, 5);
  ASSERT_FALSE(c.grasp.empty());
  EXPECT_GT(c.grasp[0].quality, 0.5);
  EXPECT_LT(AngleBetween(c.grasp[0].theta, kPi / 2 - kPi), 3.0 * kPi / 180.0);  // across y
  // An 80 x 30 top is only 30 mm wide: the 30 mm pad has no room inside the margin.
  AnalyticGraspProposerConfig large_only;
  large_only.small_pad_radius = 0.0;
  EXPECT_TRUE(ProposeAnalyticGrasps(depth, K(), roi, large_only).suction.empty());

  DepthImage empty(K().width(), K().height());
  const GraspCandidates none = ProposeAnalyticGrasps(empty, K(), roi, {});
  EXPECT_TRUE(none.suction.empty());
  EXPECT_TRUE(none.grasp.empty());
}

TEST(AnalyticProposerTest, CopesWithRealSenseNoise) {
  // sigma_z = 0.08 z^2 / (fx B), B = 50 mm: ~0.8 mm at 0.45 m (plants/rendering/depth_noise.h).
  std::mt19937 rng(3);
  auto noisy = [&](DepthImage depth) {
    for (int v = 0; v < depth.height(); ++v) {
      for (int u = 0; u < depth.width(); ++u) {
        const double z = depth(u, v);
        std::normal_distribution<double> noise(0.0, 0.08 * z * z / (K().fx() * 0.050));
        depth.set(u, v, static_cast<float>(z + noise(rng)));
      }
    }
    return depth;
  };
  const double yaw = 20.0 * kPi / 180.0;
  const GraspCandidates jaw =
      ProposeAnalyticGrasps(noisy(Render(BoxScene(0.040, 0.020, 0.025, yaw), K())), K(), PixelOf(0.0, 0.0, kTop), {});
  ASSERT_FALSE(jaw.grasp.empty());
  EXPECT_LT(AngleBetween(jaw.grasp[0].theta, WrapGraspAngle(yaw + kPi / 2)), 3.0 * kPi / 180.0);
  EXPECT_NEAR(jaw.grasp[0].width_px, Px(0.030, kTop), 2.5);
  EXPECT_GT(jaw.grasp[0].quality, 0.7);

  const GraspCandidates suction =
      ProposeAnalyticGrasps(noisy(Render(BoxScene(0.080, 0.050, 0.030), K())), K(), PixelOf(0.0, 0.0, kTop), {});
  ASSERT_FALSE(suction.suction.empty());
  const Eigen::Vector2d best = LateralOf(suction.suction[0].u, suction.suction[0].v, kTop);
  EXPECT_LT(best.norm(), 0.005);
  EXPECT_GT(suction.suction[0].quality, 0.7);
}

TEST(AnalyticProposerTest, JawCopesWithOcclusionBandsAtEdges) {
  // Stereo loses a band of ~4 px at depth jumps (plants/rendering/depth_noise.h, edge_jump 20 mm,
  // edge_width 1): the face shrinks by a pixel or two and the fingers land in holes.
  const double yaw = -40.0 * kPi / 180.0;
  const DepthImage clean = Render(BoxScene(0.040, 0.020, 0.025, yaw), K());
  DepthImage depth = clean;
  for (int v = 1; v + 1 < clean.height(); ++v) {
    for (int u = 1; u + 1 < clean.width(); ++u) {
      bool near_jump = false;
      for (int dv = -2; dv <= 1 && !near_jump; ++dv) {
        for (int du = -2; du <= 1 && !near_jump; ++du) {
          const int a = std::clamp(u + du, 0, clean.width() - 2), b = std::clamp(v + dv, 0, clean.height() - 2);
          near_jump = std::abs(clean(a, b) - clean(a + 1, b)) > 0.02 || std::abs(clean(a, b) - clean(a, b + 1)) > 0.02;
        }
      }
      if (near_jump) depth.set(u, v, 0.0f);
    }
  }
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), PixelOf(0.0, 0.0, kTop), {});
  ASSERT_FALSE(c.grasp.empty());
  EXPECT_LT(AngleBetween(c.grasp[0].theta, WrapGraspAngle(yaw + kPi / 2)), 3.0 * kPi / 180.0);
  EXPECT_NEAR(c.grasp[0].width_px, Px(0.030, kTop), 2.0) << "the face edge in the middle of the band";
  EXPECT_LT((Eigen::Vector2d(c.grasp[0].u, c.grasp[0].v) - PixelOf(0.0, 0.0, kTop)).norm(), 2.0);
  EXPECT_GT(c.grasp[0].quality, 0.7);
}

TEST(AnalyticProposerTest, SuctionSkipsAPadOverAHoleBand) {
  // A wide top whose right part the camera missed (a hole band, as a shadow): pads there would
  // hang over unknown ground.
  DepthImage depth = Render(BoxScene(0.100, 0.060, 0.025), K());
  const int u_hole = static_cast<int>(PixelOf(0.010, 0.0, kTop).x());
  for (int v = 0; v < depth.height(); ++v) {
    for (int u = u_hole; u < depth.width(); ++u) depth.set(u, v, 0.0f);
  }
  const AnalyticGraspProposerConfig config;
  const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), PixelOf(0.005, 0.0, kTop), config);
  ASSERT_FALSE(c.suction.empty());
  for (const SuctionCandidate& s : c.suction) {
    EXPECT_LE(s.u, u_hole - Px(config.edge_margin, kTop) + 1.0) << "the pad lip stays off the band";
  }
}

TEST(AnalyticProposerTest, RoiOutsideTheImageOrWithoutDepthGivesEmptyLists) {
  const DepthImage depth = Render(BoxScene(0.040, 0.020, 0.025), K());
  for (const Eigen::Vector2d& roi : {Eigen::Vector2d(-1.0, 100.0), Eigen::Vector2d(639.5, 10.0),
                                    Eigen::Vector2d(10.0, 480.0)}) {
    const GraspCandidates c = ProposeAnalyticGrasps(depth, K(), roi, {});
    EXPECT_TRUE(c.suction.empty()) << roi.transpose();
    EXPECT_TRUE(c.grasp.empty()) << roi.transpose();
  }
  const GraspCandidates edge = ProposeAnalyticGrasps(depth, K(), Eigen::Vector2d(639.4, 479.4), {});
  EXPECT_FALSE(edge.suction.empty()) << "the last pixel is inside";  // the floor, seen
}

TEST(AnalyticProposerTest, IsDeterministic) {
  const DepthImage depth = Render(BoxScene(0.060, 0.030, 0.025, 0.4), K());
  const Eigen::Vector2d roi = PixelOf(0.003, 0.002, kTop);
  const GraspCandidates a = ProposeAnalyticGrasps(depth, K(), roi, {});
  const GraspCandidates b = ProposeAnalyticGrasps(depth, K(), roi, {});
  ASSERT_EQ(a.suction.size(), b.suction.size());
  ASSERT_EQ(a.grasp.size(), b.grasp.size());
  for (size_t i = 0; i < a.grasp.size(); ++i) {
    EXPECT_EQ(a.grasp[i].u, b.grasp[i].u);
    EXPECT_EQ(a.grasp[i].theta, b.grasp[i].theta);
    EXPECT_EQ(a.grasp[i].quality, b.grasp[i].quality);
  }
  for (size_t i = 0; i < a.suction.size(); ++i) EXPECT_EQ(a.suction[i].quality, b.suction[i].quality);
}

TEST(AnalyticProposerTest, BadConfigNamesTheField) {
  const DepthImage depth(K().width(), K().height(), 0.5f);
  const Eigen::Vector2d roi(320, 240);
  auto expect_bad = [&](auto mutate, const std::string& field) {
    AnalyticGraspProposerConfig config;
    mutate(config);
    TRACEPICK_EXPECT_THROWS_MESSAGE(ProposeAnalyticGrasps(depth, K(), roi, config), std::invalid_argument,
                                    "AnalyticGraspProposerConfig: " + field);
    TRACEPICK_EXPECT_THROWS_MESSAGE(AnalyticGraspProposer{config}, std::invalid_argument, field);
  };
  expect_bad([](auto& c) { c.pad_radius = -0.01; }, "pad_radius -0.01 must be positive and finite");
  expect_bad([](auto& c) { c.search_radius = NAN; }, "search_radius");
  expect_bad([](auto& c) { c.small_pad_radius = -0.005; }, "small_pad_radius");
  expect_bad([](auto& c) { c.top_k = 0; }, "top_k 0 must be >= 1");
  expect_bad([](auto& c) { c.suction_stride_px = 0; }, "suction_stride_px");
  expect_bad([](auto& c) { c.min_pad_coverage = 1.5; }, "min_pad_coverage 1.5 must be in (0, 1]");
  expect_bad([](auto& c) { c.max_tilt = 2.0; }, "max_tilt 2");
  expect_bad([](auto& c) { c.finger_depth = 0.0; }, "finger_depth");
  expect_bad([](auto& c) { c.jaw_clearance = -1.0; }, "jaw_clearance");
  expect_bad([](auto& c) { c.jaw_angle_offsets.clear(); }, "jaw_angle_offsets is empty");
  expect_bad([](auto& c) { c.jaw_line_offsets = {0.0, INFINITY}; }, "jaw_line_offsets[1] inf is not finite");
}

TEST(AnalyticProposerTest, BadInputIsAnError) {
  const DepthImage depth(K().width(), K().height(), 0.5f);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ProposeAnalyticGrasps(DepthImage(64, 48, 0.5f), K(), Eigen::Vector2d(10, 10), {}),
                                  std::invalid_argument,
                                  "the depth image is 64 x 48 px but the intrinsics are for 640 x 480");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ProposeAnalyticGrasps(depth, K(), Eigen::Vector2d(NAN, 10), {}),
                                  std::invalid_argument,
                                  "roi_center (nan, 10) is not finite");
  const CameraIntrinsics distorted(640, 480, 400, 400, 320, 240, BrownConradyCoefficients{0.1, 0, 0, 0, 0});
  TRACEPICK_EXPECT_THROWS_MESSAGE(ProposeAnalyticGrasps(depth, distorted, Eigen::Vector2d(10, 10), {}),
                                  std::invalid_argument, "lens distortion");
}

// ---------------------------------------------------------------------------------- the blocks

TEST(AnalyticProposerTest, BlockHasTheProposerPortsAndMatchesTheFunction) {
  AnalyticGraspProposer block;
  PortHarness h(block);
  const DepthImage depth = Render(BoxScene(0.040, 0.020, 0.025, 0.3), K());
  const Eigen::Vector2d roi = PixelOf(0.0, 0.0, kTop);
  h.Fix(kProposerDepthPort, depth).Fix(kProposerIntrinsicsPort, K()).Fix(kProposerRoiCenterPort, roi);
  const GraspCandidates& out = h.Eval<GraspCandidates>(kProposerTopKPort);
  const GraspCandidates expected = ProposeAnalyticGrasps(depth, K(), roi, block.config());
  ASSERT_EQ(out.grasp.size(), expected.grasp.size());
  ASSERT_FALSE(out.grasp.empty());
  EXPECT_EQ(out.grasp[0].theta, expected.grasp[0].theta);
  EXPECT_TRUE(block.HasDirectFeedthrough(2, 0));  // roi_center -> top_k

  // A new ROI (off the image) recomputes.
  h.Fix(kProposerRoiCenterPort, Eigen::Vector2d(-10, -10));
  EXPECT_TRUE(h.Eval<GraspCandidates>(kProposerTopKPort).grasp.empty());

  h.Fix(kProposerDepthPort, DepthImage(32, 32, 0.5f));
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Eval<GraspCandidates>(kProposerTopKPort), std::invalid_argument,
                                  "AnalyticGraspProposer '::" + block.get_name() + "': the depth image is 32 x 32 px");
}

TEST(PenProposerTest, PicksExactlyAtTheRoiPixel) {
  PenGraspProposer block;
  PortHarness h(block);
  const DepthImage depth = Render(BoxScene(0.040, 0.020, 0.025), K());
  const Eigen::Vector2d roi(321.3, 238.8);
  h.Fix(kProposerDepthPort, depth).Fix(kProposerIntrinsicsPort, K()).Fix(kProposerRoiCenterPort, roi);
  const GraspCandidates& out = h.Eval<GraspCandidates>(kProposerTopKPort);
  ASSERT_EQ(out.suction.size(), 1u);
  EXPECT_TRUE(out.suction[0].found);
  EXPECT_EQ(out.suction[0].u, roi.x());
  EXPECT_EQ(out.suction[0].v, roi.y());
  EXPECT_EQ(out.suction[0].quality, 1.0);
  ASSERT_EQ(out.grasp.size(), 1u);
  EXPECT_EQ(out.grasp[0].u, roi.x());
  EXPECT_EQ(out.grasp[0].v, roi.y());
  EXPECT_EQ(out.grasp[0].theta, 0.0);
  EXPECT_EQ(out.grasp[0].quality, 1.0);
  EXPECT_NEAR(out.grasp[0].width_px, Px(0.040, kTop), 1e-3) << "the full opening at the face's depth";
  EXPECT_TRUE(block.HasDirectFeedthrough(2, 0));
}

TEST(PenProposerTest, RoiOutsideOrWithoutDepthGivesEmptyLists) {
  PenGraspProposer block;
  PortHarness h(block);
  DepthImage depth(K().width(), K().height(), 0.5f);
  for (int v = 100; v < 110; ++v) {
    for (int u = 100; u < 110; ++u) depth.set(u, v, 0.0f);
  }
  h.Fix(kProposerDepthPort, depth).Fix(kProposerIntrinsicsPort, K());
  h.Fix(kProposerRoiCenterPort, Eigen::Vector2d(-0.6, 5));
  EXPECT_TRUE(h.Eval<GraspCandidates>(kProposerTopKPort).suction.empty());
  EXPECT_TRUE(h.Eval<GraspCandidates>(kProposerTopKPort).grasp.empty());
  h.Fix(kProposerRoiCenterPort, Eigen::Vector2d(105, 105));  // in the hole, radius 2 px all holes
  EXPECT_TRUE(h.Eval<GraspCandidates>(kProposerTopKPort).suction.empty());
  h.Fix(kProposerRoiCenterPort, Eigen::Vector2d(101, 105));  // 2 px from valid depth
  EXPECT_EQ(h.Eval<GraspCandidates>(kProposerTopKPort).suction.size(), 1u);
}

TEST(PenProposerTest, MisuseAndBadConfigAreErrors) {
  PenGraspProposer block;
  PortHarness h(block);
  h.Fix(kProposerDepthPort, DepthImage(32, 32, 0.5f)).Fix(kProposerIntrinsicsPort, K()).Fix(kProposerRoiCenterPort,
                                                                                          Eigen::Vector2d(10, 10));
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Eval<GraspCandidates>(kProposerTopKPort), std::invalid_argument,
                                  "PenGraspProposer '::" + block.get_name() + "': the depth image is 32 x 32 px");
  h.Fix(kProposerDepthPort, DepthImage(K().width(), K().height(), 0.5f)).Fix(kProposerRoiCenterPort,
                                                                              Eigen::Vector2d(INFINITY, 10));
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Eval<GraspCandidates>(kProposerTopKPort), std::invalid_argument, "not finite");
  PenGraspProposerConfig bad;
  bad.jaw_max_opening = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PenGraspProposer{bad}, std::invalid_argument,
                                  "PenGraspProposerConfig: jaw_max_opening 0 m");
  bad = {};
  bad.depth_radius_px = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ProposePenGrasps(DepthImage(4, 4), CameraIntrinsics(4, 4, 2, 2, 1.5, 1.5),
                                                   Eigen::Vector2d(1, 1), bad),
                                  std::invalid_argument, "depth_radius_px -1");
}

}  // namespace
}  // namespace tracepick::perception
