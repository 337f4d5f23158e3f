// Joint-space trajectory generation for the UR10 (6 joints). Goal: BM_TrajectoryPlan <= 10 us
// on one core (Ruckig: ~20 us for a 7-DoF jerk-limited plan). Run:
//   build/benchmarks/trajectory_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The "allocs" counter is heap allocations per iteration (this program interposes malloc, which
// both operator new and Eigen use).

#include <atomic>
#include <cstddef>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Core>

#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" void* __libc_malloc(std::size_t size) noexcept;
extern "C" void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace tracepick::motion {
namespace {

constexpr int kJoints = 6;
constexpr int kPairs = 1024;

// UR10: 120 deg/s on base and shoulder, 180 deg/s on the others; accelerations and jerks of the
// order the controller uses for joint moves.
KinematicLimits Ur10Limits() {
  KinematicLimits limits;
  limits.max_velocity = (Eigen::VectorXd(kJoints) << 2.094, 2.094, 3.142, 3.142, 3.142, 3.142).finished();
  limits.max_acceleration = (Eigen::VectorXd(kJoints) << 6.0, 6.0, 8.0, 12.0, 12.0, 12.0).finished();
  limits.max_jerk = (Eigen::VectorXd(kJoints) << 150.0, 150.0, 200.0, 300.0, 300.0, 300.0).finished();
  return limits;
}

// Random start/goal pairs in [-pi, pi]^6, generated once so that the loop times planning only.
const std::vector<Eigen::VectorXd>& Configurations() {
  static const std::vector<Eigen::VectorXd> configurations = [] {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
    std::vector<Eigen::VectorXd> q(2 * kPairs, Eigen::VectorXd(kJoints));
    for (auto& v : q) {
      for (int i = 0; i < kJoints; ++i) v[i] = angle(rng);
    }
    return q;
  }();
  return configurations;
}

void ReportAllocations(benchmark::State& state, long allocations) {
  state.counters["allocs"] =
      benchmark::Counter(static_cast<double>(allocations), benchmark::Counter::kAvgIterations);
}

// Returns a fresh JointTrajectory per plan (its storage is the only allocation).
void PlanValue(benchmark::State& state, ProfileType profile, Synchronization sync) {
  const KinematicLimits limits = Ur10Limits();
  const auto& q = Configurations();
  int k = 0;
  const long before = g_allocations.load();
  for (auto _ : state) {
    const JointTrajectory trajectory = PlanPointToPoint(q[2 * k], q[2 * k + 1], limits, profile, sync);
    benchmark::DoNotOptimize(trajectory.duration());
    k = (k + 1) % kPairs;
  }
  ReportAllocations(state, g_allocations.load() - before);
}

// Replans into one trajectory, reusing its storage.
void PlanInto(benchmark::State& state, ProfileType profile, Synchronization sync) {
  const KinematicLimits limits = Ur10Limits();
  const auto& q = Configurations();
  JointTrajectory trajectory = PlanPointToPoint(q[0], q[1], limits, profile, sync);
  int k = 0;
  const long before = g_allocations.load();
  for (auto _ : state) {
    PlanPointToPoint(q[2 * k], q[2 * k + 1], limits, profile, sync, &trajectory);
    benchmark::DoNotOptimize(trajectory.duration());
    k = (k + 1) % kPairs;
  }
  ReportAllocations(state, g_allocations.load() - before);
}

// 6-joint synchronized point-to-point, trapezoidal, time-synchronized (the default).
void BM_TrajectoryPlan(benchmark::State& state) {
  PlanValue(state, ProfileType::kTrapezoidal, Synchronization::kTime);
}
BENCHMARK(BM_TrajectoryPlan);

void BM_TrajectoryPlanPhaseSynchronized(benchmark::State& state) {
  PlanValue(state, ProfileType::kTrapezoidal, Synchronization::kPhase);
}
BENCHMARK(BM_TrajectoryPlanPhaseSynchronized);

void BM_TrajectoryPlanJerkLimited(benchmark::State& state) {
  PlanValue(state, ProfileType::kJerkLimited, Synchronization::kTime);
}
BENCHMARK(BM_TrajectoryPlanJerkLimited);

void BM_TrajectoryPlanJerkLimitedPhaseSynchronized(benchmark::State& state) {
  PlanValue(state, ProfileType::kJerkLimited, Synchronization::kPhase);
}
BENCHMARK(BM_TrajectoryPlanJerkLimitedPhaseSynchronized);

void BM_TrajectoryPlanInto(benchmark::State& state) {
  PlanInto(state, ProfileType::kTrapezoidal, Synchronization::kTime);
}
BENCHMARK(BM_TrajectoryPlanInto);

void BM_TrajectoryPlanJerkLimitedInto(benchmark::State& state) {
  PlanInto(state, ProfileType::kJerkLimited, Synchronization::kTime);
}
BENCHMARK(BM_TrajectoryPlanJerkLimitedInto);

// One Evaluate (all 6 joints: position, velocity, acceleration, jerk) into a reused state, at
// pseudo-random times over a jerk-limited time-synchronized trajectory; Arg 1: phase-synchronized.
void BM_TrajectoryEvaluate(benchmark::State& state) {
  const auto& q = Configurations();
  const Synchronization sync = state.range(0) ? Synchronization::kPhase : Synchronization::kTime;
  const JointTrajectory trajectory = PlanPointToPoint(q[0], q[1], Ur10Limits(), ProfileType::kJerkLimited, sync);
  std::vector<double> times(kPairs);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> time(0.0, trajectory.duration());
  for (double& t : times) t = time(rng);
  JointTrajectory::State sample = trajectory.Evaluate(0.0);
  int k = 0;
  const long before = g_allocations.load();
  for (auto _ : state) {
    trajectory.Evaluate(times[k], &sample);
    benchmark::DoNotOptimize(sample.position.data());
    k = (k + 1) % kPairs;
  }
  ReportAllocations(state, g_allocations.load() - before);
}
BENCHMARK(BM_TrajectoryEvaluate)->Arg(0)->Arg(1);

// Evaluate on a 10-waypoint path (segment lookup by binary search).
void BM_TrajectoryEvaluatePath(benchmark::State& state) {
  const auto& q = Configurations();
  const std::vector<Eigen::VectorXd> waypoints(q.begin(), q.begin() + 10);
  const JointTrajectory trajectory = PlanPath(waypoints, Ur10Limits(), ProfileType::kJerkLimited);
  std::vector<double> times(kPairs);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> time(0.0, trajectory.duration());
  for (double& t : times) t = time(rng);
  JointTrajectory::State sample = trajectory.Evaluate(0.0);
  int k = 0;
  for (auto _ : state) {
    trajectory.Evaluate(times[k], &sample);
    benchmark::DoNotOptimize(sample.position.data());
    k = (k + 1) % kPairs;
  }
}
BENCHMARK(BM_TrajectoryEvaluatePath);

}  // namespace
}  // namespace tracepick::motion

BENCHMARK_MAIN();
