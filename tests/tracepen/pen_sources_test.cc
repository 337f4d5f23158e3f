#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/tracepen/live_pen_source.h"
#include "tracepick/systems/tracepen/pen_datagram.h"
#include "tracepick/systems/tracepen/replay_pen_source.h"
#include "tracepick/systems/tracepen/udp_pen_receiver.h"

namespace tracepick::tracepen {
namespace {

using systems::testing::PortHarness;

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ReplayPenSourceTest, CsvAndJsonLinesReplayAgainstTime) {
  const std::string csv = WriteFile("pen.csv",
                                    "t,x,y,z,qw,qx,qy,qz,button\n"
                                    "0.0,0.1,0.2,0.3,1,0,0,0,0\n"
                                    "0.05,0.11,0.2,0.3,0,1,0,0,1\n"
                                    "0.10,0.12,0.2,0.3,0,1,0,0,1\n"
                                    "0.15,0.13,0.2,0.3,1,0,0,0,0\n"
                                    "0.20,0.14,0.2,0.3,1,0,0,0,1\n");
  const std::string jsonl = WriteFile("pen.jsonl",
                                      "{\"t\": 0.0, \"p\": [0.1, 0.2, 0.3], \"q\": [1, 0, 0, 0]}\n"
                                      "{\"t\": 0.05, \"p\": [0.11, 0.2, 0.3], \"q\": [0, 1, 0, 0], \"button\": true}\n"
                                      "{\"t\": 0.10, \"p\": [0.12, 0.2, 0.3], \"q\": [0, 1, 0, 0], \"button\": true}\n"
                                      "{\"t\": 0.15, \"p\": [0.13, 0.2, 0.3], \"q\": [1, 0, 0, 0]}\n"
                                      "{\"t\": 0.20, \"p\": [0.14, 0.2, 0.3], \"q\": [1, 0, 0, 0], \"button\": true}\n");
  for (const std::string& path : {csv, jsonl}) {
    ReplayPenSource source(ReadPenRecording(path), 0.1);
    PortHarness h(source);
    h.SetTime(-0.01);
    EXPECT_FALSE(h.Eval<PenTracking>(pen_ports::kTrackingValid).valid) << path;
    h.SetTime(0.07);
    EXPECT_TRUE(h.Eval<PenTracking>(pen_ports::kTrackingValid).valid);
    EXPECT_NEAR(h.Eval<Eigen::Isometry3d>(pen_ports::kXPT).translation().x(), 0.11, 1e-12);
    // q = (w, x, y, z) = (0, 1, 0, 0): a half turn about x.
    EXPECT_NEAR(h.Eval<Eigen::Isometry3d>(pen_ports::kXPT).linear()(1, 1), -1.0, 1e-12);
    PenTouch touch = h.Eval<PenTouch>(pen_ports::kTouch);
    EXPECT_EQ(touch.sequence, 1);
    EXPECT_DOUBLE_EQ(touch.time, 0.05);  // the rising edge, not the held button
    h.SetTime(0.2);
    touch = h.Eval<PenTouch>(pen_ports::kTouch);
    EXPECT_EQ(touch.sequence, 2);
    EXPECT_NEAR(touch.X_PT.translation().x(), 0.14, 1e-12);
    h.SetTime(0.35);  // 0.15 s after the last sample, timeout 0.1 s
    const PenTracking stale = h.Eval<PenTracking>(pen_ports::kTrackingValid);
    EXPECT_FALSE(stale.valid);
    EXPECT_NE(stale.reason.find("timeout"), std::string::npos) << stale.reason;
  }
}

TEST(ReplayPenSourceTest, BadRecordingsNameFileLineAndField) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPenRecording(WriteFile("a.csv", "t,x,y,z,qw,qx,qy\n")), std::runtime_error,
                                  "a.csv:1: the CSV header has no column 'qz'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPenRecording(WriteFile("b.csv", "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0,0,0,0,1,0,0,0\n")),
                                  std::runtime_error, "b.csv:3: time 0.000000 does not increase");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPenRecording(WriteFile("c.csv", "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,2,0,0,0\n")),
                                  std::runtime_error, "c.csv:2: quaternion (w, x, y, z) = (2, 0, 0, 0) is not a unit quaternion");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPenRecording(WriteFile("d.jsonl", "{\"t\": 0, \"p\": [0, 0], \"q\": [1, 0, 0, 0]}\n")),
                                  std::runtime_error, "d.jsonl:1: field 'p' must be [x, y, z]");
}

TEST(PenDatagramTest, RoundTripsAndRejectsCorruption) {
  PenDatagram d;
  d.sequence = 42;
  d.button = true;
  d.timestamp = 12.5;
  d.p_PT = Eigen::Vector3d(0.1, -0.2, 0.3);
  d.q_PT = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  PenDatagramBytes b = EncodePenDatagram(d);
  EXPECT_EQ(b[0], 'T');  // 0x4E455054 little-endian: the bytes 'T' 'P' 'E' 'N'
  EXPECT_EQ(b[3], 'N');
  const auto back = DecodePenDatagram(b.data(), b.size());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->sequence, 42u);
  EXPECT_TRUE(back->button);
  EXPECT_EQ(back->p_PT, d.p_PT);
  EXPECT_TRUE(back->q_PT.isApprox(d.q_PT, 1e-15));
  EXPECT_EQ(Crc32(reinterpret_cast<const std::uint8_t*>("123456789"), 9), 0xCBF43926u);  // the CRC-32 check value
  std::string why;
  b[30] ^= 0x01;
  EXPECT_FALSE(DecodePenDatagram(b.data(), b.size(), &why));
  EXPECT_EQ(why, "CRC mismatch");
  EXPECT_FALSE(DecodePenDatagram(b.data(), 83, &why));
  EXPECT_EQ(why, "size 83 != 84");
}

// Sends, then polls until the receiver has seen `expected` datagrams in total (the loopback
// delivers them promptly, but not synchronously): counts, not timing, are asserted.
void PollUntil(UdpPenReceiver* r, std::int64_t expected, double now) {
  for (int i = 0; i < 200 && r->stats().total() < expected; ++i) r->Poll(now, 0.05);
}

TEST(UdpPenReceiverTest, SurvivesMalformedOversizedAndOutOfOrderDatagrams) {
  UdpPenReceiver receiver("127.0.0.1", 0);
  ASSERT_NE(receiver.port(), 0);
  UdpPenSender sender("127.0.0.1", receiver.port());
  PenDatagram d;
  d.p_PT = Eigen::Vector3d(0.5, 0.0, 0.1);
  d.sequence = 10;
  sender.Send(d);
  PollUntil(&receiver, 1, 1.0);
  EXPECT_EQ(receiver.stats().accepted, 1);
  // Garbage, a truncated datagram, an oversized one, a corrupted CRC, an old sequence, a
  // duplicate, a bad quaternion.
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  sender.SendBytes(junk, sizeof(junk));
  PenDatagramBytes good = EncodePenDatagram(d);
  sender.SendBytes(good.data(), 60);
  std::vector<std::uint8_t> big(1500, 0xAB);
  sender.SendBytes(big.data(), big.size());
  PenDatagramBytes bad_crc = good;
  bad_crc[40] ^= 0xFF;
  sender.SendBytes(bad_crc.data(), bad_crc.size());
  PenDatagram old = d;
  old.sequence = 9;
  sender.Send(old);
  sender.Send(d);  // duplicate of 10
  PenDatagram bad_q = d;
  bad_q.sequence = 11;
  bad_q.q_PT.coeffs() *= 2.0;
  sender.Send(bad_q);
  PollUntil(&receiver, 8, 2.0);
  EXPECT_EQ(receiver.stats().malformed, 4);  // junk, truncated, bad CRC, bad quaternion
  EXPECT_EQ(receiver.stats().oversized, 1);
  EXPECT_EQ(receiver.stats().out_of_order, 2);
  EXPECT_EQ(receiver.stats().accepted, 1);
  EXPECT_DOUBLE_EQ(receiver.state().receive_time, 1.0);  // nothing newer was accepted
  // It still works: a newer datagram with the button pressed is a touch.
  d.sequence = 12;
  d.button = true;
  d.p_PT.x() = 0.6;
  sender.Send(d);
  PollUntil(&receiver, 9, 3.0);
  EXPECT_EQ(receiver.stats().accepted, 2);
  EXPECT_EQ(receiver.state().touch.sequence, 1);
  EXPECT_DOUBLE_EQ(receiver.state().touch.X_PT.translation().x(), 0.6);
}

TEST(UdpPenReceiverTest, RateLimitDropsTheExcessOfAFlood) {
  UdpPenReceiverLimits limits;
  limits.burst = 5;
  limits.max_rate_hz = 100.0;
  UdpPenReceiver receiver("127.0.0.1", 0, limits);
  UdpPenSender sender("127.0.0.1", receiver.port());
  PenDatagram d;
  for (std::uint32_t i = 1; i <= 20; ++i) {
    d.sequence = i;
    sender.Send(d);
  }
  // All polls at the same `now`: the bucket holds 5, however the 20 spread over the polls.
  PollUntil(&receiver, 20, 1.0);
  EXPECT_EQ(receiver.stats().accepted, 5);
  EXPECT_EQ(receiver.stats().rate_dropped, 15);
  // 35 ms later at 100 Hz: 3.5 more tokens.
  for (std::uint32_t i = 21; i <= 30; ++i) {
    d.sequence = i;
    sender.Send(d);
  }
  PollUntil(&receiver, 30, 1.035);  // 3.5 tokens: 3 whole ones
  EXPECT_EQ(receiver.stats().accepted, 8);
}

TEST(LivePenSourceTest, ReportsTimeoutAndTrackingLossOnItsValidityPort) {
  auto receiver = std::make_shared<UdpPenReceiver>("127.0.0.1", 0);
  UdpPenSender sender("127.0.0.1", receiver->port());
  LivePenSource source(receiver, 0.01, 0.1);
  PortHarness h(source);
  h.SetTime(0.0);
  h.UnrestrictedUpdate();
  EXPECT_FALSE(h.Eval<PenTracking>(pen_ports::kTrackingValid).valid);
  PenDatagram d;
  d.sequence = 1;
  d.p_PT = Eigen::Vector3d(0.4, 0.1, 0.2);
  sender.Send(d);
  receiver->Poll(0.0, 1.0);  // make sure it arrived, stamped t = 0
  h.SetTime(0.05);
  h.UnrestrictedUpdate();
  EXPECT_TRUE(h.Eval<PenTracking>(pen_ports::kTrackingValid).valid) << h.Eval<PenTracking>(pen_ports::kTrackingValid).reason;
  EXPECT_EQ(h.Eval<Eigen::Isometry3d>(pen_ports::kXPT).translation(), d.p_PT);
  h.SetTime(0.2);
  h.UnrestrictedUpdate();
  const PenTracking stale = h.Eval<PenTracking>(pen_ports::kTrackingValid);
  EXPECT_FALSE(stale.valid);
  EXPECT_NE(stale.reason.find("timeout"), std::string::npos) << stale.reason;
  d.sequence = 2;
  d.tracking = false;
  sender.Send(d);
  receiver->Poll(0.25, 1.0);
  h.SetTime(0.3);
  h.UnrestrictedUpdate();
  EXPECT_NE(h.Eval<PenTracking>(pen_ports::kTrackingValid).reason.find("tracking lost"), std::string::npos);
}

}  // namespace
}  // namespace tracepick::tracepen
