#include "tracepick/systems/motion/trajectory/kinematic_limits.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KinematicLimits ThreeJoints() {
  return KinematicLimits{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6), Eigen::Vector3d(7, 8, 9)};
}

TEST(KinematicLimitsTest, AcceptsPositiveFiniteLimits) {
  const KinematicLimits limits = ThreeJoints();
  EXPECT_EQ(limits.num_joints(), 3);
  EXPECT_TRUE(limits.has_jerk());
  limits.Validate();
  limits.Validate(/*require_jerk=*/true);

  const KinematicLimits no_jerk{Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1)};
  EXPECT_FALSE(no_jerk.has_jerk());
  no_jerk.Validate();
}

TEST(KinematicLimitsTest, RejectsBadEntriesNamingTheJoint) {
  KinematicLimits limits = ThreeJoints();
  limits.max_velocity[1] = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(), std::logic_error,
                                  "KinematicLimits: max_velocity of joint 1 must be positive and finite, got 0");
  limits = ThreeJoints();
  limits.max_acceleration[2] = -1.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(), std::logic_error, "max_acceleration of joint 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(), std::logic_error, "got -1.5");
  limits = ThreeJoints();
  limits.max_jerk[0] = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(), std::logic_error,
                                  "max_jerk of joint 0 must be positive and finite, got nan");
  limits = ThreeJoints();
  limits.max_velocity[0] = kInf;
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(), std::logic_error, "got inf");
}

TEST(KinematicLimitsTest, RejectsMismatchedOrMissingVectors) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(KinematicLimits{}.Validate(), std::logic_error, "max_velocity is empty");
  KinematicLimits limits = ThreeJoints();
  limits.max_acceleration = Eigen::Vector2d(1, 1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(), std::logic_error,
                                  "max_acceleration has 2 entries but max_velocity has 3");
  limits = ThreeJoints();
  limits.max_jerk = Eigen::VectorXd::Ones(4);
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(), std::logic_error, "max_jerk has 4 entries but max_velocity has 3");
  limits.max_jerk.resize(0);
  limits.Validate();
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Validate(/*require_jerk=*/true), std::logic_error,
                                  "max_jerk is empty but a jerk-limited profile was requested");
}

}  // namespace
}  // namespace tracepick::motion
