// Depth-camera benchmarks: a full-bin-like scene of ~13k triangles seen from 0.5 m above.
//   build/benchmarks/rendering_benchmarks --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// The scene: a 0.6 x 0.4 x 0.2 m bin (5 boxes), 20 parts (cylinders of 80-128 segments and
// finely tessellated boxes, 300-590 triangles each) piled in it from a seeded draw, and the
// robot-ish set: three 400-segment cylinders (1.6k triangles each) at the image edges, an upper
// arm and a forearm 0.2 m below the camera and a gripper finger 0.03-0.11 m from it (crossing the
// near plane, so it exercises clipping) like the gripper seen by an eye-in-hand camera. Camera
// looking straight down at the bin from 0.5 m above the bin floor, D435i nominal intrinsics.
// The machine may be shared: compare the CPU column (single-thread work) with the Time column.
// BM_DepthRender renders depth + labels + colour on the calling thread (the figure the goal
// refers to); BM_DepthRenderDepthOnly skips the label/colour images; BM_DepthRender2Threads splits
// rows over 2 threads; BM_DepthNoise applies the default D435 noise model to the rendered image.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "tracepick/plants/rendering/depth_noise.h"
#include "tracepick/plants/rendering/depth_renderer.h"

namespace tracepick::rendering {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

void AddTriangle(TriangleMesh* m, const Vector3d& a, const Vector3d& b, const Vector3d& c,
                 const Vector3d& outward) {
  const int i = static_cast<int>(m->vertices.size());
  m->vertices.insert(m->vertices.end(), {a, b, c});
  if ((b - a).cross(c - a).dot(outward) > 0.0) {
    m->triangles.push_back({i, i + 1, i + 2});
  } else {
    m->triangles.push_back({i, i + 2, i + 1});
  }
}

// Box of full extents `size`, each face split into n x n quads (4 n^2 ... 12 n^2 triangles).
TriangleMesh Box(const Vector3d& size, int n = 1) {
  TriangleMesh m;
  const Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int sign : {-1, 1}) {
      Vector3d normal = Vector3d::Zero();
      normal[axis] = sign;
      const auto corner = [&](double s1, double s2) {
        Vector3d p;
        p[axis] = sign * h[axis];
        p[a1] = (-1 + 2 * s1) * h[a1];
        p[a2] = (-1 + 2 * s2) * h[a2];
        return p;
      };
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double s0 = double(i) / n, s1 = double(i + 1) / n, t0 = double(j) / n, t1 = double(j + 1) / n;
          AddTriangle(&m, corner(s0, t0), corner(s1, t0), corner(s1, t1), normal);
          AddTriangle(&m, corner(s0, t0), corner(s1, t1), corner(s0, t1), normal);
        }
      }
    }
  }
  return m;
}

// Closed cylinder along z with shared vertices: 4 n triangles.
TriangleMesh Cylinder(double radius, double length, int n) {
  TriangleMesh m;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -length / 2);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), length / 2);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -length / 2);
  m.vertices.emplace_back(0, 0, length / 2);
  for (int k = 0; k < n; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % n), t1 = b1 + 1;
    m.triangles.push_back({b0, b1, t1});  // counter-clockwise seen from outside
    m.triangles.push_back({b0, t1, t0});
    m.triangles.push_back({bottom, b1, b0});
    m.triangles.push_back({bottom + 1, t0, t1});
  }
  return m;
}

Isometry3d Pose(const Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

struct BinScene {
  DepthRenderer renderer;
  std::vector<Isometry3d> X_WG;
  Isometry3d X_WC;
};

BinScene MakeBinScene() {
  RenderScene scene;
  std::vector<Isometry3d> X_WG;
  // Bin: floor top at z = 0, walls 0.2 m high, 1 cm thick.
  const double L = 0.6, Wd = 0.4, H = 0.2, t = 0.01;
  const auto add = [&](TriangleMesh m, std::int32_t label, perception::Rgb c, const Isometry3d& X) {
    scene.Add(RenderMesh{std::move(m), label, c});
    X_WG.push_back(X);
  };
  const perception::Rgb grey{120, 120, 130};
  add(Box({L, Wd, t}), -10, grey, Pose({0, 0, -t / 2}));
  add(Box({t, Wd, H}), -10, grey, Pose({-L / 2, 0, H / 2}));
  add(Box({t, Wd, H}), -10, grey, Pose({L / 2, 0, H / 2}));
  add(Box({L, t, H}), -10, grey, Pose({0, -Wd / 2, H / 2}));
  add(Box({L, t, H}), -10, grey, Pose({0, Wd / 2, H / 2}));
  // Parts, seeded.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    TriangleMesh mesh;
    if (i % 2 == 0) {
      mesh = Cylinder(0.02 + 0.04 * U(rng), 0.01 + 0.04 * U(rng), 80 + 16 * (i % 4));  // 320-512 tris
    } else {
      mesh = Box({0.03 + 0.08 * U(rng), 0.03 + 0.05 * U(rng), 0.01 + 0.03 * U(rng)}, 5 + (i % 3));  // 300-588 tris
    }
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5).normalized().toRotationMatrix();
    add(std::move(mesh), i + 1, perception::Rgb{static_cast<std::uint8_t>(50 + 10 * i), 160, 90},
        Pose({(U(rng) - 0.5) * (L - 0.12), (U(rng) - 0.5) * (Wd - 0.12), 0.02 + 0.08 * U(rng)}, R));
  }
  // Robot-ish: an upper arm and forearm crossing the image edges, and a gripper finger 0.1 m from
  // the camera at the edge of the view.
  const perception::Rgb blue{60, 80, 200};
  const Eigen::Matrix3d about_y = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d about_x = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
  add(Cylinder(0.06, 0.8, 400), -1, blue, Pose({0.0, 0.18, 0.3}, about_y));
  add(Cylinder(0.05, 0.6, 400), -2, blue, Pose({0.2, 0.0, 0.3}, about_x));
  add(Cylinder(0.015, 0.08, 400), -3, blue, Pose({0.05, 0.045, 0.43}));
  // Camera 0.5 m above the floor looking down (camera z = -world z), x along world x.
  Isometry3d X_WC = Pose({0, 0, 0.5}, Eigen::AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix());
  return BinScene{DepthRenderer(std::move(scene)), std::move(X_WG), X_WC};
}

const BinScene& Scene() {
  static const BinScene scene = MakeBinScene();
  return scene;
}

perception::CameraIntrinsics Intrinsics(int width) {
  return width == 640 ? perception::CameraIntrinsics::RealSenseD435iDepth640x480()
                      : perception::CameraIntrinsics::RealSenseD435iDepth1280x720();
}

void Run(benchmark::State& state, int width, RenderOptions options) {
  const BinScene& s = Scene();
  const perception::CameraIntrinsics K = Intrinsics(width);
  RenderOutput out;
  s.renderer.Render(s.X_WG, s.X_WC, K, options, &out);  // allocate the images once
  for (auto _ : state) {
    s.renderer.Render(s.X_WG, s.X_WC, K, options, &out);
    benchmark::DoNotOptimize(out.depth.mutable_data().data());
  }
  state.counters["triangles"] = s.renderer.scene().triangle_count();
  state.counters["valid_px"] = out.depth.CountValid();
  state.counters["parts_seen"] = [&] {
    int n = 0;
    for (int i = 1; i <= 20; ++i) n += out.labels.Count(i) > 0;
    return n;
  }();
}

void BM_DepthRender(benchmark::State& state, int width) { Run(state, width, RenderOptions{}); }
void BM_DepthRenderDepthOnly(benchmark::State& state, int width) {
  RenderOptions o;
  o.labels = false;
  o.color = false;
  Run(state, width, o);
}
void BM_DepthRender2Threads(benchmark::State& state, int width) {
  RenderOptions o;
  o.threads = 2;
  Run(state, width, o);
}

void BM_DepthNoise(benchmark::State& state, int width) {
  const BinScene& s = Scene();
  const perception::CameraIntrinsics K = Intrinsics(width);
  RenderOutput clean;
  s.renderer.Render(s.X_WG, s.X_WC, K, {}, &clean);
  RandomGenerator rng(1);
  perception::DepthImage noisy = clean.depth;
  for (auto _ : state) {
    noisy.mutable_data() = clean.depth.data();
    ApplyDepthNoise({}, K, &rng, &noisy);
    benchmark::DoNotOptimize(noisy.mutable_data().data());
  }
  state.counters["valid_px"] = noisy.CountValid();
}

BENCHMARK_CAPTURE(BM_DepthRender, 640x480, 640)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DepthRender, 1280x720, 1280)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DepthRenderDepthOnly, 640x480, 640)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DepthRenderDepthOnly, 1280x720, 1280)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DepthRender2Threads, 640x480, 640)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DepthRender2Threads, 1280x720, 1280)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DepthNoise, 640x480, 640)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DepthNoise, 1280x720, 1280)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tracepick::rendering

BENCHMARK_MAIN();
