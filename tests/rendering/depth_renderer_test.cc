#include "tracepick/plants/rendering/depth_renderer.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/tests/rendering/test_meshes.h"

namespace tracepick::rendering {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using perception::CameraIntrinsics;
using testing::AddQuad;
using testing::Box;

Isometry3d Translation(double x, double y, double z) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = Vector3d(x, y, z);
  return X;
}

RenderMesh Mesh(TriangleMesh mesh, std::int32_t label, perception::Rgb color = {200, 100, 50}) {
  return RenderMesh{std::move(mesh), label, color};
}

// A one-sided rectangle (two triangles) in the plane z = 0 of its frame, facing -z (towards a camera
// looking along +z), corners (x0, y0)..(x1, y1).
TriangleMesh Rectangle(double x0, double y0, double x1, double y1) {
  TriangleMesh m;
  AddQuad(&m, {x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, {0, 0, -1});
  return m;
}

const CameraIntrinsics kK = CameraIntrinsics::RealSenseD435iDepth640x480();

TEST(DepthRendererTest, BoxFaceDepthAndPinholeFootprint) {
  const TriangleMesh box = Box({0.2, 0.1, 0.05});
  ASSERT_GT(box.Volume(), 0.0);  // wound outward
  RenderScene scene;
  scene.Add(Mesh(box, 7));
  const DepthRenderer renderer(scene);
  RenderOutput out;
  // Front face at z = 0.5 m, slightly off-centre so the edges fall between pixel centres.
  const double x_c = 0.013, y_c = -0.021, z_face = 0.5;
  renderer.Render({Translation(x_c, y_c, z_face + 0.025)}, Isometry3d::Identity(), kK, {}, &out);
  ASSERT_EQ(out.depth.width(), 640);
  ASSERT_EQ(out.depth.height(), 480);

  int u_min = 1 << 30, u_max = -1, v_min = 1 << 30, v_max = -1;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (!out.depth.IsValid(u, v)) continue;
      EXPECT_NEAR(out.depth(u, v), z_face, 1e-4) << "pixel " << u << ", " << v;
      EXPECT_EQ(out.labels(u, v), 7);
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  }
  // Pinhole footprint of the face: centres inside [u_lo, u_hi] x [v_lo, v_hi].
  const double u_lo = kK.fx() * (x_c - 0.1) / z_face + kK.cx(), u_hi = kK.fx() * (x_c + 0.1) / z_face + kK.cx();
  const double v_lo = kK.fy() * (y_c - 0.05) / z_face + kK.cy(), v_hi = kK.fy() * (y_c + 0.05) / z_face + kK.cy();
  EXPECT_NEAR(u_min, std::ceil(u_lo), 1);
  EXPECT_NEAR(u_max, std::floor(u_hi), 1);
  EXPECT_NEAR(v_min, std::ceil(v_lo), 1);
  EXPECT_NEAR(v_max, std::floor(v_hi), 1);
  // Every centre inside the footprint is filled (no holes), and nothing outside it.
  const int expected = static_cast<int>((std::floor(u_hi) - std::ceil(u_lo) + 1) *
                                        (std::floor(v_hi) - std::ceil(v_lo) + 1));
  EXPECT_EQ(out.depth.CountValid(), expected);
  EXPECT_EQ(out.labels.Count(7), expected);
  EXPECT_EQ(out.labels.Count(perception::LabelImage::kNone), 640 * 480 - expected);
  // The face is seen head-on near the optical axis: shading ~ the mesh colour; background black.
  const perception::Rgb c = out.color(static_cast<int>(kK.cx()), static_cast<int>(kK.cy()));
  EXPECT_NEAR(c.r, 200, 2);
  EXPECT_NEAR(c.g, 100, 1);
  EXPECT_NEAR(c.b, 50, 1);
  EXPECT_EQ(out.color(0, 0), (perception::Rgb{0, 0, 0}));
}

TEST(DepthRendererTest, CameraPoseAndMeshPoseCompose) {
  // The same relative pose expressed through a moved camera gives the same image.
  RenderScene scene;
  scene.Add(Mesh(Box({0.1, 0.1, 0.1}), 1));
  const DepthRenderer renderer(scene);
  Isometry3d X_WC = Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(0.7, Vector3d(0.3, -1, 0.2).normalized()).toRotationMatrix();
  X_WC.translation() = Vector3d(1, 2, 3);
  Isometry3d X_CG = Isometry3d::Identity();
  X_CG.linear() = Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  X_CG.translation() = Vector3d(0.02, 0.01, 0.6);
  RenderOutput a, b;
  renderer.Render({X_CG}, Isometry3d::Identity(), kK, {}, &a);
  renderer.Render({X_WC * X_CG}, X_WC, kK, {}, &b);
  ASSERT_GT(a.depth.CountValid(), 1000);
  int differing = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (a.labels(u, v) != b.labels(u, v)) {
        ++differing;
      } else {
        EXPECT_NEAR(a.depth(u, v), b.depth(u, v), 1e-5);
      }
    }
  }
  EXPECT_LE(differing, 10);  // only sub-1/256-px snapping differences at the silhouette
}

TEST(DepthRendererTest, TiltedPlaneMatchesAnalyticDepthPerPixel) {
  // A large rectangle turned 35 deg about y and 20 deg about x, its centre 0.6 m ahead.
  RenderScene scene;
  scene.Add(Mesh(Rectangle(-0.3, -0.3, 0.3, 0.3), 2));
  const DepthRenderer renderer(scene);
  Isometry3d X_CG = Isometry3d::Identity();
  X_CG.linear() = (Eigen::AngleAxisd(0.35 * M_PI / 1.8, Vector3d::UnitY()) *
                   Eigen::AngleAxisd(0.2 * M_PI / 1.8, Vector3d::UnitX()))
                      .toRotationMatrix();
  X_CG.translation() = Vector3d(0.01, -0.02, 0.6);
  RenderOutput out;
  renderer.Render({X_CG}, Isometry3d::Identity(), kK, {}, &out);
  // Plane n . p = d with n = the rectangle's normal (-z of G) in C.
  const Vector3d n = X_CG.linear() * Vector3d(0, 0, -1);
  const double d = n.dot(X_CG.translation());
  int hits = 0;
  double worst = 0.0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (!out.depth.IsValid(u, v)) continue;
      ++hits;
      const double z = d / n.dot(kK.RayAtUnitDepth(u, v));
      worst = std::max(worst, std::abs(out.depth(u, v) - z));
    }
  }
  EXPECT_GT(hits, 100000);
  EXPECT_LT(worst, 1e-5) << "m, worst per-pixel depth error";
}

TEST(DepthRendererTest, LabelsAndOcclusionNearerMeshWinsInAnyOrder) {
  for (const bool near_first : {true, false}) {
    RenderScene scene;
    const RenderMesh near_box = Mesh(Box({0.1, 0.1, 0.1}), 3, {255, 0, 0});
    const RenderMesh far_box = Mesh(Box({0.3, 0.3, 0.1}), -5, {0, 0, 255});
    const RenderMesh side_box = Mesh(Box({0.05, 0.05, 0.05}), 12, {0, 255, 0});
    const int i_near = scene.Add(near_first ? near_box : far_box);
    const int i_far = scene.Add(near_first ? far_box : near_box);
    scene.Add(side_box);
    const DepthRenderer renderer(scene);
    std::vector<Isometry3d> X_WG(3);
    X_WG[near_first ? i_near : i_far] = Translation(0, 0, 0.55);   // front face z = 0.5
    X_WG[near_first ? i_far : i_near] = Translation(0, 0, 0.85);   // front face z = 0.8
    X_WG[2] = Translation(-0.25, 0, 0.7);
    RenderOutput out;
    renderer.Render(X_WG, Isometry3d::Identity(), kK, {}, &out);
    const int uc = 320, vc = 240;
    EXPECT_EQ(out.labels(uc, vc), 3);
    EXPECT_NEAR(out.depth(uc, vc), 0.5, 1e-4);
    EXPECT_EQ(out.color(uc, vc).r, 255);
    EXPECT_EQ(out.color(uc, vc).b, 0);
    // Beside the near box the far one shows; its footprint minus the near one's.
    const int u_far = static_cast<int>(std::lround(kK.cx() + kK.fx() * 0.1 / 0.8));
    EXPECT_EQ(out.labels(u_far, vc), -5);
    EXPECT_NEAR(out.depth(u_far, vc), 0.8, 1e-4);
    const std::set<std::int32_t> labels(out.labels.data().data(),
                                        out.labels.data().data() + out.labels.data().size());
    EXPECT_EQ(labels, (std::set<std::int32_t>{-5, 0, 3, 12}));
    // Labels and depth agree pixel by pixel.
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        ASSERT_EQ(out.depth.IsValid(u, v), out.labels(u, v) != 0) << u << ", " << v;
      }
    }
  }
}

TEST(DepthRendererTest, TriangleCrossingTheCameraPlaneIsClippedNotDropped) {
  // A floor 1 cm below the camera (y down) from 1 m behind it to 3 m ahead, facing up (-y).
  TriangleMesh floor;
  AddQuad(&floor, {-2, 0.01, -1}, {2, 0.01, -1}, {2, 0.01, 3}, {-2, 0.01, 3}, {0, -1, 0});
  RenderScene scene;
  scene.Add(Mesh(floor, 4));
  const DepthRenderer renderer(scene);
  RenderOptions options;
  options.near = 0.05;
  RenderOutput out;
  renderer.Render({Isometry3d::Identity()}, Isometry3d::Identity(), kK, options, &out);
  // Row v sees the floor at z = fy 0.01 / (v - cy) (x within +-2 m for these rows).
  int hit_rows = 0;
  for (int v = 0; v < 480; ++v) {
    const double z = v > kK.cy() ? kK.fy() * 0.01 / (v - kK.cy()) : -1.0;
    for (int u = 0; u < 640; u += 7) {
      const double x = (u - kK.cx()) / kK.fx() * z;
      const bool seen = z >= options.near && z <= 3.0 && std::abs(x) <= 2.0;
      const bool margin = std::abs(z - options.near) < 2e-3 || std::abs(z - 3.0) < 0.2 || std::abs(std::abs(x) - 2.0) < 0.05;
      if (margin) continue;
      ASSERT_EQ(out.depth.IsValid(u, v), seen) << "pixel " << u << ", " << v << " z " << z;
      if (seen) {
        // Vertices snap to 1/256 px: on this grazing floor dz/dv = z / (v - cy) per px.
        EXPECT_NEAR(out.depth(u, v), z, z / (v - kK.cy()) / 256.0 + 1e-6 * z) << "pixel " << u << ", " << v;
        EXPECT_EQ(out.labels(u, v), 4);
      }
    }
    hit_rows += out.depth.IsValid(320, v);
  }
  // The floor is cut by the near plane at v = cy + fy 0.01 / 0.05 (= 320.4): rows below it are empty.
  EXPECT_GT(hit_rows, 60);
  EXPECT_FALSE(out.depth.IsValid(320, 330));
  EXPECT_TRUE(out.depth.IsValid(320, 318));
  // The two clipped triangles still share their diagonal exactly: rendered one by one they cover
  // disjoint pixel sets whose union is the whole floor's image.
  std::vector<int> count(640 * 480, 0);
  for (int t = 0; t < 2; ++t) {
    TriangleMesh half = floor;
    half.triangles = {floor.triangles[t]};
    RenderScene one;
    one.Add(Mesh(half, 4));
    RenderOutput part;
    DepthRenderer(one).Render({Isometry3d::Identity()}, Isometry3d::Identity(), kK, options, &part);
    EXPECT_GT(part.labels.Count(4), 1000);
    for (int i = 0; i < 640 * 480; ++i) count[i] += part.labels.data().data()[i] == 4;
  }
  for (int i = 0; i < 640 * 480; ++i) {
    ASSERT_LE(count[i], 1) << "pixel " << i % 640 << ", " << i / 640 << " written twice";
    ASSERT_EQ(count[i] == 1, out.labels.data().data()[i] == 4) << "pixel " << i % 640 << ", " << i / 640;
  }
}

TEST(DepthRendererTest, BackFacesAreCulled) {
  // From inside a closed box every face points away from the camera: nothing is drawn.
  RenderScene scene;
  scene.Add(Mesh(Box({1, 1, 1}), 1));
  const DepthRenderer renderer(scene);
  RenderOutput out;
  renderer.Render({Isometry3d::Identity()}, Isometry3d::Identity(), kK, {}, &out);
  EXPECT_EQ(out.depth.CountValid(), 0);
  // Moved ahead, its front face at z = 0.3 m is larger than the view and fills the image.
  renderer.Render({Translation(0, 0, 0.8)}, Isometry3d::Identity(), kK, {}, &out);
  EXPECT_EQ(out.depth.CountValid(), 640 * 480);
  EXPECT_NEAR(out.depth(0, 0), 0.3, 1e-5);
}

// Pixel-aligned axis rectangle: the top-left rule includes its top and left edges only.
TEST(DepthRendererTest, TopLeftRuleOnPixelCentreEdges) {
  const CameraIntrinsics K(64, 48, 100, 100, 31, 23);
  // Corners at pixel centres (11, 7) and (41, 30) at z = 1.
  const double z = 1.0;
  RenderScene scene;
  scene.Add(Mesh(Rectangle((11 - 31) / 100.0, (7 - 23) / 100.0, (41 - 31) / 100.0, (30 - 23) / 100.0), 1));
  const DepthRenderer renderer(scene);
  RenderOutput out;
  renderer.Render({Translation(0, 0, z)}, Isometry3d::Identity(), K, {}, &out);
  EXPECT_EQ(out.labels.Count(1), 30 * 23);
  EXPECT_TRUE(out.depth.IsValid(11, 7));
  EXPECT_FALSE(out.depth.IsValid(41, 15));
  EXPECT_FALSE(out.depth.IsValid(20, 30));
}

// Every pixel centre inside a tessellated surface is covered by exactly one of its triangles:
// render each triangle alone and count.
TEST(DepthRendererTest, SharedEdgesHaveNoCracksAndNoDoubleWrites) {
  const CameraIntrinsics K(160, 120, 150, 150, 79.5, 59.5);
  const int n = 6;
  // A jittered n x n grid in z = 0, tilted, 0.5 m ahead; outer boundary unjittered.
  std::vector<Vector3d> grid;
  std::uint64_t state = 12345;
  const auto jitter = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return ((state >> 33) % 1000) / 1000.0 - 0.5;
  };
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      Vector3d p(-0.2 + 0.4 * i / n, -0.15 + 0.3 * j / n, 0.0);
      if (i > 0 && i < n && j > 0 && j < n) p += Vector3d(0.05 * jitter(), 0.04 * jitter(), 0.02 * jitter());
      grid.push_back(p);
    }
  }
  TriangleMesh surface;
  surface.vertices = grid;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      // Seen from -z (the camera) with v down, (a, b, d) is counter-clockwise... let the
      // orientation check below catch a mistake.
      surface.triangles.push_back({a, c, d});
      surface.triangles.push_back({a, d, b});
    }
  }
  Isometry3d X_CG = Isometry3d::Identity();
  X_CG.linear() = Eigen::AngleAxisd(0.5, Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  X_CG.translation() = Vector3d(0, 0, 0.5);

  std::vector<int> count(160 * 120, 0);
  int total = 0;
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    TriangleMesh one;
    one.vertices = surface.vertices;
    one.triangles = {surface.triangles[t]};
    RenderScene scene;
    scene.Add(Mesh(one, 1));
    RenderOutput out;
    DepthRenderer(scene).Render({X_CG}, Isometry3d::Identity(), K, {}, &out);
    for (int v = 0; v < 120; ++v) {
      for (int u = 0; u < 160; ++u) {
        if (out.labels(u, v) == 1) ++count[v * 160 + u], ++total;
      }
    }
  }
  // Coverage of the whole surface in one render equals the sum of the parts.
  RenderScene scene;
  scene.Add(Mesh(surface, 1));
  RenderOutput whole;
  DepthRenderer(scene).Render({X_CG}, Isometry3d::Identity(), K, {}, &whole);
  EXPECT_EQ(whole.labels.Count(1), total);
  EXPECT_GT(total, 2000) << "surface faces the camera";
  // No double writes; no cracks: every centre strictly inside the outer quad is covered.
  const auto project = [&](const Vector3d& p_G) {
    const Vector3d p = X_CG * p_G;
    return Eigen::Vector2d(K.fx() * p.x() / p.z() + K.cx(), K.fy() * p.y() / p.z() + K.cy());
  };
  const Eigen::Vector2d q[4] = {project(grid[0]), project(grid[n]), project(grid[(n + 1) * (n + 1) - 1]),
                                project(grid[n * (n + 1)])};
  int inside = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      ASSERT_LE(count[v * 160 + u], 1) << "pixel " << u << ", " << v << " written twice";
      // Inside the convex outer quad by more than 0.01 px from each edge (either orientation).
      double min_side = 1e9, max_side = -1e9;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d e = q[(k + 1) % 4] - q[k];
        const double side = (e.x() * (v - q[k].y()) - e.y() * (u - q[k].x())) / e.norm();
        min_side = std::min(min_side, side);
        max_side = std::max(max_side, side);
      }
      if (min_side > 0.01 || max_side < -0.01) {
        ++inside;
        EXPECT_EQ(count[v * 160 + u], 1) << "crack at pixel " << u << ", " << v;
      }
    }
  }
  EXPECT_GT(inside, 2000);
}

TEST(DepthRendererTest, ThreadsGiveIdenticalImages) {
  RenderScene scene;
  for (int i = 0; i < 5; ++i) scene.Add(Mesh(Box({0.05 + 0.01 * i, 0.04, 0.03}), i + 1));
  const DepthRenderer renderer(scene);
  std::vector<Isometry3d> X_WG;
  for (int i = 0; i < 5; ++i) {
    Isometry3d X = Translation(-0.1 + 0.05 * i, 0.02 * i - 0.04, 0.4 + 0.03 * i);
    X.linear() = Eigen::AngleAxisd(0.3 * i, Vector3d(1, 0.5 * i, 0.2).normalized()).toRotationMatrix();
    X_WG.push_back(X);
  }
  RenderOutput one, two;
  RenderOptions options;
  renderer.Render(X_WG, Isometry3d::Identity(), kK, options, &one);
  options.threads = 2;
  renderer.Render(X_WG, Isometry3d::Identity(), kK, options, &two);
  EXPECT_GT(one.depth.CountValid(), 5000);
  EXPECT_TRUE(one.depth.data() == two.depth.data());
  EXPECT_TRUE(one.labels.data() == two.labels.data());
  EXPECT_EQ(one.color.data(), two.color.data());
}

TEST(DepthRendererTest, OneRendererServesConcurrentThreads) {
  RenderScene scene;
  for (int i = 0; i < 4; ++i) scene.Add(Mesh(Box({0.06, 0.05, 0.04 + 0.01 * i}), i + 1));
  const DepthRenderer renderer(scene);
  const auto poses = [](int frame) {
    std::vector<Isometry3d> X_WG;
    for (int i = 0; i < 4; ++i) {
      Isometry3d X = Translation(-0.09 + 0.06 * i, 0.01 * frame, 0.45 + 0.02 * i);
      X.linear() = Eigen::AngleAxisd(0.2 * frame + i, Vector3d(1, 1, i).normalized()).toRotationMatrix();
      X_WG.push_back(X);
    }
    return X_WG;
  };
  // Sequential reference images, then the same frames rendered from two threads at once.
  std::vector<RenderOutput> reference(8), concurrent(8);
  for (int k = 0; k < 8; ++k) renderer.Render(poses(k), Isometry3d::Identity(), kK, {}, &reference[k]);
  std::thread other([&] {
    for (int k = 0; k < 8; k += 2) renderer.Render(poses(k), Isometry3d::Identity(), kK, {}, &concurrent[k]);
  });
  for (int k = 1; k < 8; k += 2) renderer.Render(poses(k), Isometry3d::Identity(), kK, {}, &concurrent[k]);
  other.join();
  for (int k = 0; k < 8; ++k) {
    EXPECT_GT(reference[k].depth.CountValid(), 1000);
    EXPECT_TRUE(reference[k].depth.data() == concurrent[k].depth.data()) << "frame " << k;
    EXPECT_TRUE(reference[k].labels.data() == concurrent[k].labels.data()) << "frame " << k;
  }
}

TEST(DepthRendererTest, HugeAndGrazingGeometryBeyondTheGuardBand) {
  // A 2 km square 1 m ahead projects ~800k px beyond the image: it is clipped in 3D, not overflowed.
  RenderScene scene;
  scene.Add(Mesh(Rectangle(-1000, -1000, 1000, 1000), 1));
  const DepthRenderer renderer(scene);
  RenderOutput out;
  renderer.Render({Translation(0, 0, 1)}, Isometry3d::Identity(), kK, {}, &out);
  EXPECT_EQ(out.labels.Count(1), 640 * 480);
  for (int v = 0; v < 480; v += 17) {
    for (int u = 0; u < 640; u += 13) EXPECT_NEAR(out.depth(u, v), 1.0, 1e-6);
  }
  // The same square as a floor 0.1 m below the camera, seen up to a far plane of 500 m.
  Isometry3d X_CG = Translation(0, 0.1, 0);
  X_CG.linear() = Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitX()).toRotationMatrix();  // normal -y
  RenderOptions options;
  options.far = 500;
  renderer.Render({X_CG}, Isometry3d::Identity(), kK, options, &out);
  int checked = 0;
  for (int v = static_cast<int>(kK.cy()) + 1; v < 480; ++v) {
    const double z = kK.fy() * 0.1 / (v - kK.cy());
    if (z > 400) continue;
    ASSERT_TRUE(out.depth.IsValid(100, v)) << "row " << v;
    EXPECT_NEAR(out.depth(100, v), z, z / (v - kK.cy()) / 256.0 + 1e-6 * z) << "row " << v;
    ++checked;
  }
  EXPECT_GT(checked, 200);
  EXPECT_EQ(out.depth.CountValid(), out.labels.Count(1));
}

TEST(DepthRendererTest, FarPlaneAndOptionalImages) {
  RenderScene scene;
  scene.Add(Mesh(Box({0.1, 0.1, 0.1}), 1));
  const DepthRenderer renderer(scene);
  RenderOptions options;
  options.far = 0.4;
  RenderOutput out;
  renderer.Render({Translation(0, 0, 0.55)}, Isometry3d::Identity(), kK, options, &out);
  EXPECT_EQ(out.depth.CountValid(), 0);  // face at 0.5 m lies beyond far
  // Depth only: label and colour images keep their old content and size.
  options = RenderOptions{};
  options.labels = false;
  options.color = false;
  out = RenderOutput{};
  renderer.Render({Translation(0, 0, 0.55)}, Isometry3d::Identity(), kK, options, &out);
  EXPECT_GT(out.depth.CountValid(), 1000);
  EXPECT_EQ(out.labels.width(), 1);
  EXPECT_EQ(out.color.width(), 1);
  // Colour without labels.
  options.color = true;
  renderer.Render({Translation(0, 0, 0.55)}, Isometry3d::Identity(), kK, options, &out);
  EXPECT_EQ(out.color.width(), 640);
  EXPECT_GT(out.color(320, 240).r, 150);
}

TEST(DepthRendererTest, BadInputGivesClearErrors) {
  RenderScene scene;
  TriangleMesh broken = Box({0.1, 0.1, 0.1});
  broken.triangles[3] = {0, 1, 99};
  TRACEPICK_EXPECT_THROWS_MESSAGE(scene.Add(Mesh(broken, 1)), std::invalid_argument, "mesh 0 (label 1)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(scene.Add(Mesh(broken, 1)), std::invalid_argument, "vertex 99");
  TRACEPICK_EXPECT_THROWS_MESSAGE(scene.Add(Mesh(TriangleMesh{}, 2)), std::invalid_argument, "no triangles");
  TRACEPICK_EXPECT_THROWS_MESSAGE(scene.Add(Mesh(Box({0.1, 0.1, 0.1}), 0)), std::invalid_argument, "label 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(scene.mesh(0), std::out_of_range, "index 0");
  scene.Add(Mesh(Box({0.1, 0.1, 0.1}), 1));
  scene.Add(Mesh(Box({0.1, 0.1, 0.1}), 2));
  const DepthRenderer renderer(scene);
  RenderOutput out;
  const Isometry3d I = Isometry3d::Identity();
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I}, I, kK, {}, &out), std::invalid_argument,
                                  "got 1 poses X_WG for a scene of 2 meshes");
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I, I}, I, kK, {}, nullptr), std::invalid_argument, "out is null");
  Isometry3d bad = I;
  bad.translation().x() = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I, bad}, I, kK, {}, &out), std::invalid_argument,
                                  "X_WG[1] is not finite");
  bad = I;
  bad.linear() *= 2.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I, I}, bad, kK, {}, &out), std::invalid_argument,
                                  "camera pose X_WC is not a rigid transform");
  RenderOptions options;
  options.near = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I, I}, I, kK, options, &out), std::invalid_argument,
                                  "RenderOptions.near = 0");
  options = RenderOptions{};
  options.far = 0.01;
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I, I}, I, kK, options, &out), std::invalid_argument,
                                  "RenderOptions.far");
  options = RenderOptions{};
  options.threads = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I, I}, I, kK, options, &out), std::invalid_argument,
                                  "RenderOptions.threads");
  perception::BrownConradyCoefficients distortion;
  distortion.k1 = 0.1;
  const CameraIntrinsics distorted(64, 48, 50, 50, 32, 24, distortion);
  TRACEPICK_EXPECT_THROWS_MESSAGE(renderer.Render({I, I}, I, distorted, {}, &out), std::invalid_argument,
                                  "distortion");
}

TEST(DepthRendererTest, EmptySceneRendersNothing) {
  const DepthRenderer renderer{RenderScene{}};
  RenderOutput out;
  out.labels = perception::LabelImage(640, 480, 5);  // stale content is overwritten
  renderer.Render({}, Isometry3d::Identity(), kK, {}, &out);
  EXPECT_EQ(out.depth.CountValid(), 0);
  EXPECT_EQ(out.labels.Count(perception::LabelImage::kNone), 640 * 480);
}

TEST(DepthRendererTest, ResizesOutputToIntrinsics) {
  RenderScene scene;
  scene.Add(Mesh(Box({0.1, 0.1, 0.1}), 1));
  const DepthRenderer renderer(scene);
  RenderOutput out;
  renderer.Render({Translation(0, 0, 0.55)}, Isometry3d::Identity(), CameraIntrinsics::RealSenseD435iDepth1280x720(),
                  {}, &out);
  EXPECT_EQ(out.depth.width(), 1280);
  EXPECT_EQ(out.labels.height(), 720);
  EXPECT_EQ(out.color.width(), 1280);
  renderer.Render({Translation(0, 0, 0.55)}, Isometry3d::Identity(), kK, {}, &out);
  EXPECT_EQ(out.depth.width(), 640);
  EXPECT_EQ(out.labels.height(), 480);
}

}  // namespace
}  // namespace tracepick::rendering
