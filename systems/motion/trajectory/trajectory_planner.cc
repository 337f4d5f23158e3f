#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "tracepick/systems/motion/trajectory/trajectory_checks.h"

namespace tracepick::motion {
namespace internal {

// The planners' access to a JointTrajectory's storage.
class JointTrajectoryWriter {
 public:
  // Sizes `trajectory` for `num_segments` segments of `num_joints` joints, reusing its storage.
  static void Reset(int num_joints, int num_segments, ProfileType profile, Synchronization synchronization,
                    JointTrajectory* trajectory) {
    trajectory->profile_type_ = profile;
    trajectory->synchronization_ = synchronization;
    trajectory->waypoints_.resize(num_joints, num_segments + 1);
    trajectory->start_times_.resize(num_segments + 1);
    trajectory->start_times_[0] = 0.0;
    const int profiles = synchronization == Synchronization::kTime ? num_joints * num_segments : num_segments;
    if (profile == ProfileType::kTrapezoidal) {
      trajectory->trapezoids_.resize(profiles);
      trajectory->double_s_.clear();
    } else {
      trajectory->double_s_.resize(profiles);
      trajectory->trapezoids_.clear();
    }
  }
  static Eigen::MatrixXd& waypoints(JointTrajectory* trajectory) { return trajectory->waypoints_; }
  static std::vector<double>& start_times(JointTrajectory* trajectory) { return trajectory->start_times_; }
  static TrapezoidalProfile* trapezoids(JointTrajectory* trajectory, int segment) {
    return trajectory->trapezoids_.data() + trajectory->profile_index(segment);
  }
  static DoubleSProfile* double_s(JointTrajectory* trajectory, int segment) {
    return trajectory->double_s_.data() + trajectory->profile_index(segment);
  }
};

}  // namespace internal

namespace {

using internal::JointTrajectoryWriter;
using Vector = Eigen::Ref<const Eigen::VectorXd>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One profile family, so that the synchronization code is written once.
struct Trapezoidal {
  using Profile = TrapezoidalProfile;
  static Profile TimeOptimal(double d, const KinematicLimits& l, int i) {
    return Profile::TimeOptimal(d, l.max_velocity[i], l.max_acceleration[i]);
  }
  static Profile WithDuration(double d, const KinematicLimits& l, int i, double T) {
    return Profile::WithDuration(d, l.max_velocity[i], l.max_acceleration[i], T);
  }
  // The path parameter's limits: the tightest of limit_i * length / |delta_i| over joints.
  static Profile PathOptimal(double length, const Vector& q0, const Vector& q1,
                             const KinematicLimits& l) {
    double v = kInf, a = kInf;
    for (Eigen::Index i = 0; i < q0.size(); ++i) {
      const double share = std::abs(q1[i] - q0[i]) / length;  // in [0, 1]
      if (share == 0.0) continue;
      v = std::min(v, l.max_velocity[i] / share);
      a = std::min(a, l.max_acceleration[i] / share);
    }
    return Profile::TimeOptimal(length, v, a);
  }
};

struct JerkLimited {
  using Profile = DoubleSProfile;
  static Profile TimeOptimal(double d, const KinematicLimits& l, int i) {
    return Profile::TimeOptimal(d, l.max_velocity[i], l.max_acceleration[i], l.max_jerk[i]);
  }
  static Profile WithDuration(double d, const KinematicLimits& l, int i, double T) {
    return Profile::WithDuration(d, l.max_velocity[i], l.max_acceleration[i], l.max_jerk[i], T);
  }
  static Profile PathOptimal(double length, const Vector& q0, const Vector& q1,
                             const KinematicLimits& l) {
    double v = kInf, a = kInf, j = kInf;
    for (Eigen::Index i = 0; i < q0.size(); ++i) {
      const double share = std::abs(q1[i] - q0[i]) / length;
      if (share == 0.0) continue;
      v = std::min(v, l.max_velocity[i] / share);
      a = std::min(a, l.max_acceleration[i] / share);
      j = std::min(j, l.max_jerk[i] / share);
    }
    return Profile::TimeOptimal(length, v, a, j);
  }
};

// Plans one segment into `profiles` (num_joints for kTime, one for kPhase); returns its duration.
template <typename Family>
double PlanSegment(const Vector& q0, const Vector& q1, const KinematicLimits& limits,
                   Synchronization synchronization, typename Family::Profile* profiles) {
  const int n = static_cast<int>(q0.size());
  if (synchronization == Synchronization::kPhase) {
    double length = 0.0;
    for (int i = 0; i < n; ++i) length = std::max(length, std::abs(q1[i] - q0[i]));
    profiles[0] = length > 0.0 ? Family::PathOptimal(length, q0, q1, limits) : typename Family::Profile();
    return profiles[0].duration();
  }
  // Each joint's minimum time; the slowest sets T and keeps its optimal profile, the others
  // are stretched to T (their lower cruise velocity solved in closed form).
  double duration = 0.0;
  for (int i = 0; i < n; ++i) {
    profiles[i] = Family::TimeOptimal(q1[i] - q0[i], limits, i);
    duration = std::max(duration, profiles[i].duration());
  }
  for (int i = 0; i < n; ++i) {
    if (profiles[i].duration() < duration && profiles[i].distance() != 0.0) {
      profiles[i] = Family::WithDuration(q1[i] - q0[i], limits, i, duration);
    }
  }
  return duration;
}

void CheckLimits(const KinematicLimits& limits, ProfileType profile) {
  limits.Validate(profile == ProfileType::kJerkLimited);
}

// `name` is "q_start", "q_goal" or "waypoint" (then with its `index`); the message is built only
// on a throw, so the check costs nothing on the hot path.
void CheckPosition(const char* where, const char* name, int index, const Vector& q, int num_joints) {
  const auto label = [&] { return std::string(name) + (index >= 0 ? " " + std::to_string(index) : ""); };
  if (q.size() != num_joints) {
    internal::ThrowBadArgument(where, label() + " has " + std::to_string(q.size()) + " entries but the limits have " +
                                          std::to_string(num_joints) + " joints");
  }
  for (int i = 0; i < num_joints; ++i) {
    if (!std::isfinite(q[i])) {
      internal::ThrowBadArgument(where, label() + ", joint " + std::to_string(i) + " must be finite, got " +
                                            internal::NumberText(q[i]));
    }
  }
}

// Finite positions can still be too far apart to subtract (|q| near 1e308); caught before the
// trajectory is touched, so that a throw leaves it unchanged.
void CheckStep(const char* where, int segment, const Vector& q0, const Vector& q1) {
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    if (!std::isfinite(q1[i] - q0[i])) {
      internal::ThrowBadArgument(where, "the motion of joint " + std::to_string(i) +
                                            (segment >= 0 ? " in segment " + std::to_string(segment) : "") +
                                            " overflows");
    }
  }
}

// Plans the checked waypoints waypoint(0) .. waypoint(count - 1) into `trajectory`.
template <typename Family, typename Waypoint>
void PlanChecked(int count, const Waypoint& waypoint, const KinematicLimits& limits, ProfileType profile,
                 Synchronization synchronization, JointTrajectory* trajectory) {
  const int n = limits.num_joints();
  const int segments = count - 1;
  JointTrajectoryWriter::Reset(n, segments, profile, synchronization, trajectory);
  Eigen::MatrixXd& columns = JointTrajectoryWriter::waypoints(trajectory);
  std::vector<double>& start_times = JointTrajectoryWriter::start_times(trajectory);
  for (int k = 0; k < count; ++k) columns.col(k) = waypoint(k);
  for (int k = 0; k < segments; ++k) {
    typename Family::Profile* profiles;
    if constexpr (std::is_same_v<Family, Trapezoidal>) {
      profiles = JointTrajectoryWriter::trapezoids(trajectory, k);
    } else {
      profiles = JointTrajectoryWriter::double_s(trajectory, k);
    }
    const double duration = PlanSegment<Family>(waypoint(k), waypoint(k + 1), limits, synchronization, profiles);
    start_times[k + 1] = start_times[k] + duration;
  }
}

template <typename Waypoint>
void Plan(int count, const Waypoint& waypoint, const KinematicLimits& limits, ProfileType profile,
          Synchronization synchronization, JointTrajectory* trajectory) {
  if (profile == ProfileType::kTrapezoidal) {
    PlanChecked<Trapezoidal>(count, waypoint, limits, profile, synchronization, trajectory);
  } else {
    PlanChecked<JerkLimited>(count, waypoint, limits, profile, synchronization, trajectory);
  }
}

void CheckOutput(const char* where, const JointTrajectory* trajectory) {
  if (trajectory == nullptr) internal::ThrowBadArgument(where, "trajectory is null");
}

}  // namespace

void PlanPointToPoint(const Eigen::Ref<const Eigen::VectorXd>& q_start,
                      const Eigen::Ref<const Eigen::VectorXd>& q_goal, const KinematicLimits& limits,
                      ProfileType profile, Synchronization synchronization, JointTrajectory* trajectory) {
  constexpr char kWhere[] = "PlanPointToPoint";
  CheckOutput(kWhere, trajectory);
  CheckLimits(limits, profile);
  CheckPosition(kWhere, "q_start", -1, q_start, limits.num_joints());
  CheckPosition(kWhere, "q_goal", -1, q_goal, limits.num_joints());
  CheckStep(kWhere, -1, q_start, q_goal);
  const auto waypoint = [&](int k) -> const Eigen::Ref<const Eigen::VectorXd>& {
    return k == 0 ? q_start : q_goal;
  };
  Plan(2, waypoint, limits, profile, synchronization, trajectory);
}

JointTrajectory PlanPointToPoint(const Eigen::Ref<const Eigen::VectorXd>& q_start,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_goal,
                                 const KinematicLimits& limits, ProfileType profile,
                                 Synchronization synchronization) {
  JointTrajectory trajectory;
  PlanPointToPoint(q_start, q_goal, limits, profile, synchronization, &trajectory);
  return trajectory;
}

void PlanPath(const std::vector<Eigen::VectorXd>& waypoints, const KinematicLimits& limits, ProfileType profile,
              Synchronization synchronization, JointTrajectory* trajectory) {
  constexpr char kWhere[] = "PlanPath";
  CheckOutput(kWhere, trajectory);
  if (waypoints.empty()) internal::ThrowBadArgument(kWhere, "the waypoint list is empty");
  CheckLimits(limits, profile);
  for (size_t k = 0; k < waypoints.size(); ++k) {
    CheckPosition(kWhere, "waypoint", static_cast<int>(k), waypoints[k], limits.num_joints());
    if (k > 0) CheckStep(kWhere, static_cast<int>(k) - 1, waypoints[k - 1], waypoints[k]);
  }
  const auto waypoint = [&](int k) -> const Eigen::VectorXd& { return waypoints[k]; };
  Plan(static_cast<int>(waypoints.size()), waypoint, limits, profile, synchronization, trajectory);
}

JointTrajectory PlanPath(const std::vector<Eigen::VectorXd>& waypoints, const KinematicLimits& limits,
                         ProfileType profile, Synchronization synchronization) {
  JointTrajectory trajectory;
  PlanPath(waypoints, limits, profile, synchronization, &trajectory);
  return trajectory;
}

}  // namespace tracepick::motion
