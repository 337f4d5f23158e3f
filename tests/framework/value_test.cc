#include "tracepick/common/value.h"

#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick {
namespace {

TEST(ValueTest, HoldsAndCopiesItsValue) {
  auto value = AbstractValue::Make(std::string("pick"));
  EXPECT_TRUE(value->is_type<std::string>());
  EXPECT_FALSE(value->is_type<int>());
  EXPECT_EQ(value->get_value<std::string>(), "pick");
  value->get_mutable_value<std::string>() += "ed";
  auto clone = value->Clone();
  value->set_value<std::string>("changed");
  EXPECT_EQ(clone->get_value<std::string>(), "picked");
  clone->SetFrom(*value);
  EXPECT_EQ(clone->get_value<std::string>(), "changed");
}

TEST(ValueTest, WrongTypeThrowsNamingBothTypes) {
  auto value = AbstractValue::Make(3.5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(value->get_value<int>(), std::logic_error, "requested a value of type int");
  TRACEPICK_EXPECT_THROWS_MESSAGE(value->get_value<int>(), std::logic_error, "has type double");
  EXPECT_EQ(value->maybe_get_value<int>(), nullptr);
  ASSERT_NE(value->maybe_get_value<double>(), nullptr);
  EXPECT_EQ(*value->maybe_get_value<double>(), 3.5);
}

TEST(ValueTest, SetFromAnotherTypeThrowsAndKeepsTheValue) {
  auto value = AbstractValue::Make(std::string("kept"));
  auto other = AbstractValue::Make(7);
  TRACEPICK_EXPECT_THROWS_MESSAGE(value->SetFrom(*other), std::logic_error, "cannot copy a value of type int");
  EXPECT_EQ(value->get_value<std::string>(), "kept");
}

TEST(ValueTest, TypeNamesAreReadable) {
  EXPECT_EQ(AbstractValue::Make(Eigen::VectorXd(3))->type_name(), "Eigen::VectorXd");
  EXPECT_EQ(AbstractValue::Make(std::string())->type_name(), "std::string");
}

TEST(RandomGeneratorTest, SeedsAreReproducibleAndDistinct) {
  RandomGenerator a(42), b(42), c(43);
  const auto a1 = a(), b1 = b(), c1 = c();
  EXPECT_EQ(a1, b1);
  EXPECT_NE(a1, c1);
  EXPECT_EQ(DeriveSeed(1, 5), DeriveSeed(1, 5));
  EXPECT_NE(DeriveSeed(1, 5), DeriveSeed(1, 6));
  EXPECT_NE(DeriveSeed(1, 5), DeriveSeed(2, 5));
  const double u = a.Uniform();
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
}

}  // namespace
}  // namespace tracepick
