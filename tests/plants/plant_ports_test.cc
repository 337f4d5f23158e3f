#include <gtest/gtest.h>

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::plants {
namespace {

TEST(GripperCommandTest, DefaultsAreInsideTable42) {
  EXPECT_NO_THROW(GripperCommand{}.Validate());
}

TEST(GripperCommandTest, EachOutOfRangeFieldIsNamedWithItsRange) {
  GripperCommand c;
  c.speed_mm_s = 1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument, "speed_mm_s = 1 is outside 2 - 120 mm/s");
  c = {};
  c.force_n = 11;
  TRACEPICK_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument, "force_n = 11");
  c = {};
  c.distance_mm = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument, "distance_mm = -1");
  c = {};
  c.module_strength = 256;
  TRACEPICK_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument, "module_strength = 256");
  c = {};
  c.inside_grip = c.outside_grip = true;
  TRACEPICK_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument, "both set");
}

TEST(PadSizeTest, ThesisDiametersAndNamesRoundTrip) {
  EXPECT_DOUBLE_EQ(PadDiameter(PadSize::kLarge), 0.030);
  EXPECT_DOUBLE_EQ(PadDiameter(PadSize::kMedium), 0.010);
  EXPECT_DOUBLE_EQ(PadDiameter(PadSize::kSmall), 0.006);
  for (PadSize pad : {PadSize::kLarge, PadSize::kMedium, PadSize::kSmall}) {
    EXPECT_EQ(ParsePadSize(PadName(pad)), pad);
  }
  EXPECT_EQ(ParsePadSize("small"), PadSize::kSmall);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePadSize("XL"), std::invalid_argument, "'XL' is not one of L, M, S");
}

TEST(PlantPortsTest, CollisionShapesNamePadsByTheirSize) {
  EXPECT_EQ(PadOfCollision("pad_L"), PadSize::kLarge);
  EXPECT_EQ(PadOfCollision("pad_M"), PadSize::kMedium);
  EXPECT_EQ(PadOfCollision("pad_S_fitting"), PadSize::kSmall);
  for (const char* other : {"pad", "pad_", "pad_X", "pad_Lx", "tube", "", "Pad_L", "xpad_L"}) {
    EXPECT_FALSE(PadOfCollision(other).has_value()) << other;
  }
}

}  // namespace
}  // namespace tracepick::plants
