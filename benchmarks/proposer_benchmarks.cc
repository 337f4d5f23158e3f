// Grasp proposer benchmarks (issue #8 baselines): one proposal on a 640 x 480 depth image.
//   build/benchmarks/proposer_benchmarks --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// BM_AnalyticProposer is the case: the pen on a housing-sized box among others in a bin,
// RealSense-like noise. BM_AnalyticProposerOnFloor is the worst case (the pen on the bin floor:
// the segment grows to its limit). BM_PenProposer is the floor of what any proposer costs.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/proposers/analytic_grasp_proposer.h"
#include "tracepick/perception/proposers/pen_grasp_proposer.h"

namespace tracepick::perception {
namespace {

constexpr double kFloor = 0.475;  // camera 0.45 m above a 25-30 mm part

struct TopFace {
  Eigen::Vector2d centre;  // lateral, camera frame
  double length, width, height, yaw;
};

struct Scene {
  CameraIntrinsics K = CameraIntrinsics::RealSenseD435iDepth640x480();
  DepthImage depth{640, 480};
};

// Box tops over a floor (walls are not drawn: the camera looks straight down), noise sigma_z =
// 0.08 z^2 / (fx 0.05) (~0.8 mm), seeded.
const Scene& TheScene() {
  static const Scene scene = [] {
    Scene s;
    const std::vector<TopFace> boxes{{{0.0, 0.0}, 0.078, 0.040, 0.030, 0.35},
                                     {{0.070, 0.040}, 0.040, 0.020, 0.025, -0.6},
                                     {{-0.080, -0.030}, 0.060, 0.050, 0.020, 0.1},
                                     {{0.020, -0.070}, 0.028, 0.028, 0.035, 0.8}};
    std::mt19937_64 rng(1);
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const Eigen::Vector3d ray = s.K.RayAtUnitDepth(u, v);
        double z = kFloor;
        for (const TopFace& b : boxes) {
          const double top = kFloor - b.height;
          const Eigen::Vector2d p = Eigen::Rotation2Dd(-b.yaw) * (top * ray.head<2>() - b.centre);
          if (std::abs(p.x()) <= b.length / 2 && std::abs(p.y()) <= b.width / 2) z = std::min(z, top);
        }
        std::normal_distribution<double> noise(0.0, 0.08 * z * z / (s.K.fx() * 0.050));
        s.depth.set(u, v, static_cast<float>(z + noise(rng)));
      }
    }
    return s;
  }();
  return scene;
}

void BM_AnalyticProposer(benchmark::State& state) {
  const Scene& s = TheScene();
  const Eigen::Vector2d roi(s.K.cx() + 4.0, s.K.cy() - 3.0);  // on the housing-sized box
  const AnalyticGraspProposerConfig config;
  for (auto _ : state) {
    GraspCandidates c = ProposeAnalyticGrasps(s.depth, s.K, roi, config);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_AnalyticProposer)->Unit(benchmark::kMillisecond);

void BM_AnalyticProposerOnFloor(benchmark::State& state) {
  const Scene& s = TheScene();
  const Eigen::Vector2d roi(s.K.cx() - 100.0, s.K.cy() + 120.0);  // bare floor
  const AnalyticGraspProposerConfig config;
  for (auto _ : state) {
    GraspCandidates c = ProposeAnalyticGrasps(s.depth, s.K, roi, config);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_AnalyticProposerOnFloor)->Unit(benchmark::kMillisecond);

void BM_PenProposer(benchmark::State& state) {
  const Scene& s = TheScene();
  const Eigen::Vector2d roi(s.K.cx() + 4.0, s.K.cy() - 3.0);
  for (auto _ : state) {
    GraspCandidates c = ProposePenGrasps(s.depth, s.K, roi);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_PenProposer)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tracepick::perception

BENCHMARK_MAIN();
