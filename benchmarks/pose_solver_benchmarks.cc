// Pose solver benchmarks: one grasp pose from a 640 x 480 depth image of a noisy tilted plane.
//   build/benchmarks/pose_solver_benchmarks --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// BM_PoseSolve is the case (suction, surface normal, radius 5 px, sigma 1 mm); the others
// show how the cost grows with the neighbourhood and what the jaw and the camera axis cost.
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/systems/pick/grasp_pose_solver.h"

namespace tracepick::pick {
namespace {

using perception::CameraIntrinsics;
using perception::DepthImage;

constexpr double kPi = 3.14159265358979323846;

struct Scene {
  CameraIntrinsics K = CameraIntrinsics::RealSenseD435iDepth640x480();
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  DepthImage depth{640, 480};
};

// The camera 0.5 m above a plane tilted by 20 deg, depth noise sigma 1 mm (seeded).
const Scene& TheScene() {
  static const Scene scene = [] {
    Scene s;
    s.X_RC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
    s.X_RC.translation() = Eigen::Vector3d(0.6, 0.1, 0.5);
    const Eigen::Vector3d n_R = Eigen::AngleAxisd(20 * kPi / 180, Eigen::Vector3d(0.866, 0.5, 0)) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d n_C = s.X_RC.linear().transpose() * n_R;
    const Eigen::Vector3d q_C = s.X_RC.inverse() * Eigen::Vector3d(0.6, 0.1, 0.0);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, 0.001);
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const double t = n_C.dot(q_C) / n_C.dot(s.K.RayAtUnitDepth(u, v));
        s.depth.mutable_data()(v, u) = static_cast<float>(t + noise(rng));
      }
    }
    return s;
  }();
  return scene;
}

void Run(benchmark::State& state, const GraspPoseSolverConfig& config, bool with_angle) {
  const Scene& s = TheScene();
  const GraspPoseSolver solver(config);
  int k = 0;
  int failures = 0;
  for (auto _ : state) {
    // Walk over pixels so the depths are not the same cache lines every time.
    const double u = 200 + (k * 37) % 240;
    const double v = 150 + (k * 53) % 180;
    ++k;
    const GraspPoseResult r = solver.Solve(u, v, s.depth, s.K, s.X_RC, with_angle ? std::optional<double>(0.4) : std::nullopt);
    failures += r.ok() ? 0 : 1;
    benchmark::DoNotOptimize(r.X_RT);
  }
  state.counters["failures"] = failures;
}

GraspPoseSolverConfig Config(double radius_px) {
  GraspPoseSolverConfig config;
  config.neighbourhood_radius = radius_px;
  return config;
}

void BM_PoseSolve(benchmark::State& state) { Run(state, Config(5), false); }
BENCHMARK(BM_PoseSolve);

void BM_PoseSolveRadius(benchmark::State& state) { Run(state, Config(static_cast<double>(state.range(0))), false); }
BENCHMARK(BM_PoseSolveRadius)->Arg(10)->Arg(20)->Arg(40);

void BM_PoseSolveJaw(benchmark::State& state) {
  GraspPoseSolverConfig config = Config(5);
  config.tool = GraspTool::kJaw;
  Run(state, config, true);
}
BENCHMARK(BM_PoseSolveJaw);

void BM_PoseSolveCameraAxis(benchmark::State& state) {
  GraspPoseSolverConfig config = Config(5);
  config.approach = ApproachMode::kCameraAxis;
  Run(state, config, false);
}
BENCHMARK(BM_PoseSolveCameraAxis);

}  // namespace
}  // namespace tracepick::pick

BENCHMARK_MAIN();
