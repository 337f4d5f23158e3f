#include "tracepick/plants/hardware/rtde_protocol.h"

#include <gtest/gtest.h>

#include <limits>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::hardware {
namespace {

std::vector<RtdeValue> OneOfEachType() {
  return {true,
          std::uint8_t{200},
          std::uint32_t{4000000000u},
          std::uint64_t{0x0123456789ABCDEFull},
          std::int32_t{-123456},
          -1.5e-3,
          std::array<double, 3>{1.0, -2.0, 3.25},
          std::array<double, 6>{0.1, 0.2, 0.3, -0.4, -0.5, 6.0},
          std::array<std::int32_t, 6>{-1, 2, -3, 4, std::numeric_limits<std::int32_t>::min(), 6},
          std::array<std::uint32_t, 6>{1, 2, 3, 4, 5, std::numeric_limits<std::uint32_t>::max()}};
}

RtdeRecipe RecipeOf(const std::vector<RtdeValue>& values) {
  RtdeRecipe r;
  r.id = 7;
  for (std::size_t i = 0; i < values.size(); ++i) {
    r.names.push_back("f" + std::to_string(i));
    r.types.push_back(TypeOf(values[i]));
  }
  return r;
}

TEST(RtdeProtocolTest, EveryDataTypeRoundTripsWithItsWireSize) {
  const auto values = OneOfEachType();
  const RtdeRecipe recipe = RecipeOf(values);
  const auto payload = EncodeDataPayload(recipe, values);
  EXPECT_EQ(payload.size(), recipe.PayloadSize());
  EXPECT_EQ(payload.size(), 1u + 1 + 1 + 4 + 8 + 4 + 8 + 24 + 48 + 24 + 24);
  EXPECT_EQ(DecodeDataPayload(recipe, payload), values);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(ParseRtdeType(RtdeTypeName(static_cast<RtdeType>(t))), static_cast<RtdeType>(t));
}

TEST(RtdeProtocolTest, BigEndianLayoutMatchesTheGuide) {
  // 'V' request for protocol 2: size 5 (header included), type 'V', uint16 2.
  ByteWriter w;
  w.PutU16(2);
  EXPECT_EQ(EncodePacket(rtde_type::kRequestProtocolVersion, w.bytes()),
            (std::vector<std::uint8_t>{0x00, 0x05, 'V', 0x00, 0x02}));
  ByteWriter d;
  d.PutDouble(1.0);  // IEEE 754 0x3FF0000000000000, most significant byte first
  EXPECT_EQ(d.bytes(), (std::vector<std::uint8_t>{0x3F, 0xF0, 0, 0, 0, 0, 0, 0}));
  ByteWriter i;
  i.PutI32(-2);
  EXPECT_EQ(i.bytes(), (std::vector<std::uint8_t>{0xFF, 0xFF, 0xFF, 0xFE}));
}

TEST(RtdeProtocolTest, FramerSplitsAStreamFedByteByByte) {
  std::vector<std::uint8_t> stream = EncodePacket('S', {});
  const auto m = EncodePacket('M', EncodeTextMessage({"hello", "tracepick", RtdeTextMessage::kWarning}));
  stream.insert(stream.end(), m.begin(), m.end());
  RtdePacketFramer framer;
  std::vector<RtdePacket> packets;
  for (std::uint8_t b : stream) {
    framer.Append(&b, 1);
    while (auto p = framer.Next()) packets.push_back(*p);
  }
  ASSERT_EQ(packets.size(), 2u);
  EXPECT_EQ(packets[0].type, 'S');
  EXPECT_TRUE(packets[0].payload.empty());
  EXPECT_EQ(DecodeTextMessage(packets[1].payload), (RtdeTextMessage{"hello", "tracepick", RtdeTextMessage::kWarning}));
  EXPECT_EQ(framer.buffered(), 0u);
}

TEST(RtdeProtocolTest, MalformedAndOversizedHeadersAreRejected) {
  RtdePacketFramer framer(100);
  const std::uint8_t bad[] = {0x00, 0x02, 'U'};
  framer.Append(bad, 3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(framer.Next(), RtdeError, "size field 2 is smaller than the 3-byte header");
  RtdePacketFramer small(100);
  const std::uint8_t big[] = {0x01, 0x00, 'U'};
  small.Append(big, 3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(small.Next(), RtdeError, "oversized package 'U' (85): size field 256 exceeds");
  EXPECT_THROW(EncodePacket('M', std::vector<std::uint8_t>(70000)), RtdeError);
}

TEST(RtdeProtocolTest, TruncatedAndTrailingPayloadsNameTheField) {
  const auto values = OneOfEachType();
  const RtdeRecipe recipe = RecipeOf(values);
  auto payload = EncodeDataPayload(recipe, values);
  auto truncated = payload;
  truncated.resize(truncated.size() - 3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeDataPayload(recipe, truncated), RtdeError,
                                  "truncated data package: field 'f9' needs 24 bytes, 21 left");
  auto longer = payload;
  longer.push_back(0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeDataPayload(recipe, longer), RtdeError, "1 unexpected trailing bytes");
  auto other = payload;
  other[0] = 3;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeDataPayload(recipe, other), RtdeError, "recipe 3, expected recipe 7");
  auto bad_bool = payload;
  bad_bool[1] = 2;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeDataPayload(recipe, bad_bool), RtdeError, "BOOL field 'f0' has value 2");
}

TEST(RtdeProtocolTest, EncodingChecksValuesAgainstTheRecipe) {
  RtdeRecipe r;
  r.id = 1;
  r.names = {"speed_slider_fraction"};
  r.types = {RtdeType::kDouble};
  TRACEPICK_EXPECT_THROWS_MESSAGE(EncodeDataPayload(r, {std::int32_t{1}}), RtdeError,
                                  "field 'speed_slider_fraction' is DOUBLE, got a INT32");
  TRACEPICK_EXPECT_THROWS_MESSAGE(EncodeDataPayload(r, {}), RtdeError, "1 fields, got 0 values");
  TRACEPICK_EXPECT_THROWS_MESSAGE(r.IndexOf("x"), RtdeError, "no field 'x'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseRtdeType("FLOAT"), RtdeError, "unknown field type 'FLOAT'");
}

TEST(RtdeProtocolTest, TextMessagesRoundTripAndRejectBadLevels) {
  const RtdeTextMessage m{"servo stopped", "tracepick", RtdeTextMessage::kError};
  EXPECT_EQ(DecodeTextMessage(EncodeTextMessage(m)), m);
  auto bytes = EncodeTextMessage(m);
  bytes.back() = 9;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeTextMessage(bytes), RtdeError, "warning level 9");
  bytes.resize(4);
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeTextMessage(bytes), RtdeError, "truncated text message: field 'message'");
  EXPECT_EQ(SplitCommaList("a,b,,c"), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_TRUE(SplitCommaList("").empty());
}

}  // namespace
}  // namespace tracepick::hardware
