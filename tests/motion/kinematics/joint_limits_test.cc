#include "tracepick/systems/motion/kinematics/joint_limits.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::motion {
namespace {

constexpr double kPi = M_PI;

Eigen::VectorXd V(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(JointLimitsTest, Ur10Default) {
  const JointLimits limits = JointLimits::Ur10Default();
  EXPECT_EQ(limits.name(), "ur10_default");
  ASSERT_EQ(limits.size(), 6);
  EXPECT_EQ(limits.joint_names()[0], "shoulder_pan_joint");
  EXPECT_EQ(limits.joint_names()[5], "wrist_3_joint");
  EXPECT_TRUE(limits.lower().isApprox(Eigen::VectorXd::Constant(6, -2 * kPi)));
  EXPECT_TRUE(limits.upper().isApprox(Eigen::VectorXd::Constant(6, 2 * kPi)));
  EXPECT_TRUE(limits.velocity().isApprox(V({2 * kPi / 3, 2 * kPi / 3, kPi, kPi, kPi, kPi})));
  EXPECT_TRUE(limits.acceleration().isApprox(Eigen::VectorXd::Constant(6, 5.0)));
}

TEST(JointLimitsTest, ThesisTable41IsVerbatim) {
  const JointLimits limits = JointLimits::ThesisTable41();
  EXPECT_EQ(limits.name(), "thesis_table_4_1");
  // Table 4.1: (2.094, 2.16), (-pi, pi), (1.0472, pi), (2.9, 2 pi), (-pi, pi), (-pi, pi).
  EXPECT_EQ(limits.lower(), V({2.094, -kPi, 1.0472, 2.9, -kPi, -kPi}));
  EXPECT_EQ(limits.upper(), V({2.16, kPi, kPi, 2 * kPi, kPi, kPi}));
  // The shoulder-pan range as printed is only 3.8 degrees wide (kept as printed).
  EXPECT_NEAR((limits.upper()[0] - limits.lower()[0]) * 180 / kPi, 3.78, 0.01);
}

TEST(JointLimitsTest, NamedSets) {
  EXPECT_EQ(JointLimits::Named("ur10_default").name(), "ur10_default");
  EXPECT_EQ(JointLimits::Named("thesis_table_4_1").name(), "thesis_table_4_1");
  EXPECT_EQ(JointLimits::NamedSetNames().size(), 2u);
  TRACEPICK_EXPECT_THROWS_MESSAGE(JointLimits::Named("ur5"), std::logic_error,
                                  "no named set 'ur5' (known: ur10_default, thesis_table_4_1)");
}

TEST(JointLimitsTest, ChecksConfigurationsAndNamesTheViolatingJoint) {
  const JointLimits limits = JointLimits::ThesisTable41();
  const Eigen::VectorXd inside = V({2.1, 0.0, 2.0, 3.0, 0.0, 0.0});
  EXPECT_TRUE(limits.Contains(inside));
  EXPECT_FALSE(limits.FindViolation(inside).has_value());
  EXPECT_NO_THROW(limits.CheckContains(inside));

  const Eigen::VectorXd outside = V({2.1, 0.0, 0.5, 3.0, 0.0, 0.0});
  EXPECT_FALSE(limits.Contains(outside));
  const auto violation = limits.FindViolation(outside);
  ASSERT_TRUE(violation.has_value());
  EXPECT_EQ(violation->index, 2);
  EXPECT_EQ(violation->joint_name, "elbow_joint");
  EXPECT_DOUBLE_EQ(violation->value, 0.5);
  EXPECT_EQ(violation->ToString(), "joint 2 (elbow_joint) = 0.5 is outside [1.0472, 3.14159]");
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.CheckContains(outside), std::runtime_error,
                                  "JointLimits 'thesis_table_4_1': joint 2 (elbow_joint) = 0.5 is outside");

  // Tolerance, the bounds themselves, and NaN.
  EXPECT_TRUE(limits.Contains(V({2.094, -kPi, 1.0472, 2 * kPi, kPi, kPi})));
  EXPECT_FALSE(limits.Contains(V({2.0939, 0, 2, 3, 0, 0})));
  EXPECT_TRUE(limits.Contains(V({2.0939, 0, 2, 3, 0, 0}), 1e-3));
  EXPECT_EQ(limits.FindViolation(V({2.1, 0, 2, 3, std::nan(""), 0}))->joint_name, "wrist_2_joint");
  TRACEPICK_EXPECT_THROWS_MESSAGE(limits.Contains(V({1, 2})), std::logic_error, "q has 2 entries, the set has 6 joints");
}

TEST(JointLimitsTest, RejectsInconsistentSets) {
  const std::vector<std::string> names = {"a", "b"};
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(2);
  TRACEPICK_EXPECT_THROWS_MESSAGE(JointLimits("s", names, V({0}), one, one, one), std::logic_error,
                                  "JointLimits 's': 2 joint names but 1 lower");
  TRACEPICK_EXPECT_THROWS_MESSAGE(JointLimits("s", names, V({0, 2}), one, one, one), std::logic_error,
                                  "joint 1 (b): needs lower <= upper, got [2, 1]");
  TRACEPICK_EXPECT_THROWS_MESSAGE(JointLimits("s", names, -one, one, V({1, 0}), one), std::logic_error,
                                  "joint 1 (b): velocity and acceleration limits must be > 0");
}

}  // namespace
}  // namespace tracepick::motion
