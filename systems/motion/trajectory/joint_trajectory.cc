#include "tracepick/systems/motion/trajectory/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "tracepick/systems/motion/trajectory/trajectory_checks.h"

namespace tracepick::motion {
namespace {

constexpr double kMaxSamples = 1e8;

void Resize(Eigen::VectorXd* v, int n) {
  if (v->size() != n) v->resize(n);
}

void Rest(const Eigen::MatrixXd& waypoints, int column, JointTrajectory::State* state) {
  state->position = waypoints.col(column);
  state->velocity.setZero();
  state->acceleration.setZero();
  state->jerk.setZero();
}

}  // namespace

double JointTrajectory::segment_start_time(int k) const {
  if (k < 0 || k > num_segments()) {
    internal::ThrowBadArgument("JointTrajectory::segment_start_time",
                               "segment " + std::to_string(k) + " is out of range [0, " +
                                   std::to_string(num_segments()) + "]");
  }
  return start_times_.empty() ? 0.0 : start_times_[k];
}

std::vector<double> JointTrajectory::BreakTimes() const {
  std::vector<double> times(start_times_);
  const int n = num_joints();
  const int per_segment = synchronization_ == Synchronization::kTime ? n : 1;
  for (int k = 0; k < num_segments(); ++k) {
    const double start = start_times_[k];
    const double end = start_times_[k + 1];
    for (int p = 0; p < per_segment; ++p) {
      const int index = profile_index(k) + p;
      auto add = [&](const auto& switches) {
        for (double s : switches) times.push_back(std::min(start + s, end));
      };
      if (profile_type_ == ProfileType::kTrapezoidal) {
        add(trapezoids_[index].switch_times());
      } else {
        add(double_s_[index].switch_times());
      }
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

template <typename Profile>
void JointTrajectory::EvaluateSegment(const std::vector<Profile>& profiles, int segment, double tau,
                                      State* state) const {
  const int n = num_joints();
  const auto q0 = waypoints_.col(segment);
  if (synchronization_ == Synchronization::kTime) {
    const Profile* joint_profiles = profiles.data() + profile_index(segment);
    for (int i = 0; i < n; ++i) {
      const ProfileSample s = joint_profiles[i].Evaluate(tau);
      state->position[i] = q0[i] + s.position;
      state->velocity[i] = s.velocity;
      state->acceleration[i] = s.acceleration;
      state->jerk[i] = s.jerk;
    }
    return;
  }
  const Profile& path = profiles[profile_index(segment)];
  const double length = path.distance();
  if (length == 0.0) {
    Rest(waypoints_, segment, state);
    return;
  }
  const auto q1 = waypoints_.col(segment + 1);
  const ProfileSample s = path.Evaluate(tau);
  const double fraction = s.position / length;
  const double velocity = s.velocity / length;
  const double acceleration = s.acceleration / length;
  const double jerk = s.jerk / length;
  for (int i = 0; i < n; ++i) {
    const double delta = q1[i] - q0[i];
    state->position[i] = q0[i] + delta * fraction;
    state->velocity[i] = delta * velocity;
    state->acceleration[i] = delta * acceleration;
    state->jerk[i] = delta * jerk;
  }
}

void JointTrajectory::Evaluate(double t, State* state) const {
  internal::CheckTime("JointTrajectory::Evaluate", t);
  const int n = num_joints();
  Resize(&state->position, n);
  Resize(&state->velocity, n);
  Resize(&state->acceleration, n);
  Resize(&state->jerk, n);
  if (waypoints_.cols() == 0) return;
  // Exact waypoints at rest outside (0, duration).
  if (t >= duration()) {
    Rest(waypoints_, static_cast<int>(waypoints_.cols()) - 1, state);
    return;
  }
  if (!(t > 0.0)) {
    Rest(waypoints_, 0, state);
    return;
  }
  // The segment is the number of interior boundaries at or before t.
  const auto first_interior = start_times_.begin() + 1;
  const int k = static_cast<int>(std::upper_bound(first_interior, start_times_.end() - 1, t) - first_interior);
  const double tau = t - start_times_[k];
  if (profile_type_ == ProfileType::kTrapezoidal) {
    EvaluateSegment(trapezoids_, k, tau, state);
  } else {
    EvaluateSegment(double_s_, k, tau, state);
  }
}

JointTrajectory::State JointTrajectory::Evaluate(double t) const {
  State state;
  Evaluate(t, &state);
  return state;
}

JointTrajectory::Samples JointTrajectory::Sample(double dt) const {
  constexpr char kWhere[] = "JointTrajectory::Sample";
  internal::CheckPositiveFinite(kWhere, "dt", dt);
  const double T = duration();
  if (T / dt > kMaxSamples) {
    internal::ThrowBadArgument(kWhere, "dt " + internal::NumberText(dt) + " gives more than 1e8 samples over " +
                                           internal::NumberText(T) + " s");
  }
  // Samples k * dt <= T, then T itself unless the last one landed on it.
  int count = static_cast<int>(std::floor(T / dt)) + 1;
  while (count > 1 && (count - 1) * dt > T) --count;
  const bool add_end = (count - 1) * dt < T;
  const int total = count + (add_end ? 1 : 0);

  const int n = num_joints();
  Samples samples;
  samples.times.resize(total);
  samples.position.resize(n, total);
  samples.velocity.resize(n, total);
  samples.acceleration.resize(n, total);
  samples.jerk.resize(n, total);
  State state;
  for (int i = 0; i < total; ++i) {
    const double t = i < count ? i * dt : T;
    Evaluate(t, &state);
    samples.times[i] = t;
    samples.position.col(i) = state.position;
    samples.velocity.col(i) = state.velocity;
    samples.acceleration.col(i) = state.acceleration;
    samples.jerk.col(i) = state.jerk;
  }
  return samples;
}

}  // namespace tracepick::motion
