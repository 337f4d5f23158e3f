#include "tracepick/systems/motion/collision/allowed_collision_matrix.h"

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::motion {
namespace {

TEST(AllowedCollisionMatrixTest, PairsAreUnorderedAndKeepTheirFirstReason) {
  AllowedCollisionMatrix acm;
  EXPECT_TRUE(acm.empty());
  acm.Allow("wrist_3_link", "gripper_body", AllowedCollisionReason::kAdjacent);
  acm.Allow("gripper_body", "wrist_3_link");  // same pair: stays "adjacent"
  acm.Allow("table", "base_link");
  EXPECT_EQ(acm.size(), 2);
  EXPECT_TRUE(acm.IsAllowed("gripper_body", "wrist_3_link"));
  EXPECT_TRUE(acm.IsAllowed("base_link", "table"));
  EXPECT_FALSE(acm.IsAllowed("base_link", "gripper_body"));
  const auto entries = acm.entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].a, "base_link");
  EXPECT_EQ(entries[0].b, "table");
  EXPECT_EQ(entries[0].reason, AllowedCollisionReason::kUser);
  EXPECT_EQ(entries[1].a, "gripper_body");
  EXPECT_STREQ(to_string(entries[1].reason), "adjacent");
}

TEST(AllowedCollisionMatrixTest, DisallowAndRemoveAll) {
  AllowedCollisionMatrix acm;
  acm.Allow("a", "b");
  acm.Allow("a", "c");
  acm.Allow("b", "c");
  EXPECT_TRUE(acm.Disallow("b", "a"));
  EXPECT_FALSE(acm.Disallow("a", "b"));
  acm.RemoveAll("c");
  EXPECT_TRUE(acm.empty());
}

TEST(AllowedCollisionMatrixTest, RejectsSelfPairsAndEmptyNames) {
  AllowedCollisionMatrix acm;
  TRACEPICK_EXPECT_THROWS_MESSAGE(acm.Allow("tcp", "tcp"), std::logic_error, "pair 'tcp' with itself");
  TRACEPICK_EXPECT_THROWS_MESSAGE(acm.Allow("", "tcp"), std::logic_error, "empty");
}

}  // namespace
}  // namespace tracepick::motion
