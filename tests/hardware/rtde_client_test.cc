#include "tracepick/plants/hardware/rtde_client.h"

#include <gtest/gtest.h>

#include "rtde_test_server.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::hardware {
namespace {

using testing::RtdeTestServer;

class RtdeClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_.variables = {{"timestamp", RtdeType::kDouble},
                         {"actual_q", RtdeType::kVector6d},
                         {"robot_mode", RtdeType::kInt32},
                         {"actual_digital_input_bits", RtdeType::kUint64},
                         {"runtime_state", RtdeType::kUint32},
                         {"output_bit_register_64", RtdeType::kBool},
                         {"speed_slider_mask", RtdeType::kUint32},
                         {"standard_digital_output_mask", RtdeType::kUint8},
                         {"actual_TCP_force", RtdeType::kVector6d},
                         {"elbow_position", RtdeType::kVector3d},
                         {"joint_mode", RtdeType::kVector6Int32},
                         {"actual_current_as_uint", RtdeType::kVector6Uint32},
                         {"input_double_register_0", RtdeType::kDouble},
                         {"input_int_register_0", RtdeType::kInt32}};
  }
  RtdeClient Connect() { return RtdeClient("127.0.0.1", server_.port(), 2.0); }
  RtdeTestServer server_;
};

TEST_F(RtdeClientTest, HandshakeVersionAndControlVersion) {
  RtdeClient client = Connect();
  EXPECT_TRUE(client.RequestProtocolVersion(2));
  EXPECT_EQ(server_.requested_protocol(), 2);
  const UrControlVersion v = client.GetUrControlVersion();
  EXPECT_EQ(v.major, 5u);
  EXPECT_EQ(v.minor, 11u);
  EXPECT_EQ(v.bugfix, 1u);
  EXPECT_EQ(v.build, 108u);
}

TEST_F(RtdeClientTest, RefusedProtocolVersionIsReported) {
  server_.accept_protocol = false;
  RtdeClient client = Connect();
  EXPECT_FALSE(client.RequestProtocolVersion(2));
}

TEST_F(RtdeClientTest, EveryTypeRoundTripsThroughOutputRecipeAndDataPackages) {
  RtdeClient client = Connect();
  const std::vector<std::string> names{"output_bit_register_64", "standard_digital_output_mask", "runtime_state",
                                       "actual_digital_input_bits", "robot_mode", "timestamp", "elbow_position",
                                       "actual_TCP_force", "joint_mode", "actual_current_as_uint"};
  const RtdeRecipe recipe = client.SetupOutputs(names, 500.0);
  EXPECT_EQ(recipe.id, 1);
  EXPECT_EQ(server_.output_frequency(), 500.0);
  ASSERT_EQ(recipe.types.size(), 10u);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(recipe.types[t], static_cast<RtdeType>(t)) << names[t];
  client.Start();
  EXPECT_TRUE(server_.started());
  const std::vector<RtdeValue> values{true,
                                      std::uint8_t{3},
                                      std::uint32_t{1},
                                      std::uint64_t{1ull << 40},
                                      std::int32_t{7},
                                      12.5,
                                      std::array<double, 3>{0.1, 0.2, 0.3},
                                      std::array<double, 6>{1, 2, 3, 4, 5, 6},
                                      std::array<std::int32_t, 6>{-1, -2, 253, 4, 5, 6},
                                      std::array<std::uint32_t, 6>{9, 8, 7, 6, 5, 4}};
  server_.SendOutputs(values);
  const auto received = client.ReceiveOutputs(2.0);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(*received, values);
  // Only the newest of several buffered packages counts.
  auto newer = values;
  newer[5] = 13.0;
  server_.SendOutputs(values);
  server_.SendOutputs(newer);
  server_.SendText({"ping", "server", RtdeTextMessage::kInfo});
  client.Pause();  // its reply comes after the packages above: they are all buffered now
  const auto latest = client.ReceiveOutputs(0.0);
  ASSERT_TRUE(latest.has_value());
  EXPECT_EQ(std::get<double>((*latest)[5]), 13.0);
  EXPECT_FALSE(client.ReceiveOutputs(0.0).has_value());
  const auto texts = client.TakeTextMessages();
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_EQ(texts[0].message, "ping");
  EXPECT_EQ(client.packages_received(), 3u);
}

TEST_F(RtdeClientTest, InputsAndTextMessagesReachTheServer) {
  RtdeClient client = Connect();
  const RtdeRecipe in = client.SetupInputs({"input_double_register_0", "input_int_register_0"});
  EXPECT_EQ(in.id, 2);
  client.SendInputs(in, {0.25, std::int32_t{-5}});
  client.SendTextMessage({"hello", "tracepick", RtdeTextMessage::kWarning});
  const auto inputs = server_.WaitForInputs(1);
  ASSERT_EQ(inputs.size(), 1u);
  EXPECT_EQ(inputs[0], (std::vector<RtdeValue>{0.25, std::int32_t{-5}}));
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.SendInputs(in, {0.25, 1.0}), RtdeError,
                                  "field 'input_int_register_0' is INT32, got a DOUBLE");
}

TEST_F(RtdeClientTest, UnknownAndInUseVariablesNameTheVariable) {
  server_.in_use = {"input_int_register_0"};
  RtdeClient client = Connect();
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.SetupOutputs({"timestamp", "actual_qq"}, 125.0), RtdeError,
                                  "output recipe refused: actual_qq NOT_FOUND");
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.SetupInputs({"input_double_register_0", "input_int_register_0"}), RtdeError,
                                  "input recipe refused: input_int_register_0 IN_USE");
}

TEST_F(RtdeClientTest, UnexpectedRecipeResponsesAreRejected) {
  RtdeClient client = Connect();
  ByteWriter w;
  w.PutU8(1);
  w.PutString("DOUBLE");  // one type for two names
  server_.next_setup_reply_override = w.bytes();
  server_.override_setup_reply = true;
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.SetupOutputs({"timestamp", "actual_q"}, 125.0), RtdeError,
                                  "lists 1 types for 2 requested variables (timestamp,actual_q)");
  ByteWriter t;
  t.PutU8(1);
  t.PutString("FLOAT");
  server_.next_setup_reply_override = t.bytes();
  server_.override_setup_reply = true;
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.SetupOutputs({"timestamp"}, 125.0), RtdeError, "unknown field type 'FLOAT'");
  ByteWriter z;
  z.PutU8(0);
  z.PutString("DOUBLE");
  server_.next_setup_reply_override = z.bytes();
  server_.override_setup_reply = true;
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.SetupOutputs({"timestamp"}, 125.0), RtdeError, "recipe id 0");
  server_.next_setup_reply_override = {};
  server_.override_setup_reply = true;
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.SetupOutputs({"timestamp"}, 125.0), RtdeError,
                                  "truncated output setup reply: field 'recipe_id'");
}

TEST_F(RtdeClientTest, UnexpectedPackageWhileWaitingForAReplyIsAnError) {
  RtdeClient client = Connect();
  server_.ignore_requests = true;
  server_.WaitForClient();
  server_.SendRaw(EncodePacket('X', {1, 2}));
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.GetUrControlVersion(), RtdeError, "unexpected package 'X' (88) of 2 payload bytes");
}

TEST_F(RtdeClientTest, MissingReplyTimesOut) {
  server_.ignore_requests = true;
  RtdeClient client("127.0.0.1", server_.port(), 0.1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.Start(), RtdeError, "no reply 'S' (83) within");
}

TEST_F(RtdeClientTest, MalformedDataPackagesAreRejected) {
  RtdeClient client = Connect();
  client.SetupOutputs({"timestamp", "robot_mode"}, 125.0);
  // Too short for the recipe.
  ByteWriter w;
  w.PutU8(1);
  w.PutDouble(1.0);
  server_.SendRaw(EncodePacket(rtde_type::kDataPackage, w.bytes()));
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.ReceiveOutputs(2.0), RtdeError, "field 'robot_mode' needs 4 bytes, 0 left");
}

TEST_F(RtdeClientTest, OversizedPackagesAreRejected) {
  RtdeClient client("127.0.0.1", server_.port(), 2.0, 64);
  client.SetupOutputs({"timestamp"}, 125.0);
  server_.SendRaw(EncodePacket(rtde_type::kTextMessage, std::vector<std::uint8_t>(100, 'a')));
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.ReceiveOutputs(2.0), RtdeError, "size field 103 exceeds the limit of 64");
}

TEST_F(RtdeClientTest, DataPackageOfAnotherRecipeIsRejected) {
  RtdeClient client = Connect();
  client.SetupOutputs({"timestamp"}, 125.0);
  ByteWriter w;
  w.PutU8(5);
  w.PutDouble(1.0);
  server_.SendRaw(EncodePacket(rtde_type::kDataPackage, w.bytes()));
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.ReceiveOutputs(2.0), RtdeError, "recipe 5, expected recipe 1");
}

TEST_F(RtdeClientTest, ConnectionDropIsSurfaced) {
  RtdeClient client = Connect();
  client.SetupOutputs({"timestamp"}, 125.0);
  server_.Drop();
  TRACEPICK_EXPECT_THROWS_MESSAGE(client.ReceiveOutputs(2.0), RtdeError, "connection closed by 127.0.0.1:");
  EXPECT_FALSE(client.is_open());
}

TEST_F(RtdeClientTest, DropInTheMiddleOfAPackageSaysSo) {
  RtdeClient client = Connect();
  client.SetupOutputs({"timestamp"}, 125.0);
  auto bytes = EncodePacket(rtde_type::kDataPackage, {1, 0, 0, 0, 0, 0, 0, 0, 0});
  bytes.resize(6);
  server_.SendRaw(bytes);
  server_.Drop();
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      {
        for (int i = 0; i < 3; ++i) client.ReceiveOutputs(1.0);
      },
      RtdeError, "in the middle of a package (6 bytes)");
}

TEST(RtdeClientConnectTest, NobodyListeningIsAClearError) {
  int port;
  {
    TcpListener l(0);
    port = l.port();
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(RtdeClient("127.0.0.1", port, 0.5), RtdeError, "cannot connect to 127.0.0.1:");
}

}  // namespace
}  // namespace tracepick::hardware
