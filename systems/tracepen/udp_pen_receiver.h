#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "tracepick/systems/tracepen/pen_datagram.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::tracepen {

/// Bounds on what the receiver accepts per Poll.
struct UdpPenReceiverLimits {
  /// Rate limit on valid datagrams, a token bucket over the callers' `now`: at most
  /// max_rate_hz on average and `burst` at once; the excess counts as rate_dropped. A tracker
  /// streams ~100-250 Hz; a faster sender is misbehaving.
  double max_rate_hz{1000.0};
  int burst{64};
  int max_read_per_poll{4096};    ///< stop reading after this many (a flood cannot stall a poll)
  int receive_buffer_bytes{65536};  ///< SO_RCVBUF: the kernel drops what does not fit
};

/// Counters, for diagnostics and tests.
struct UdpPenReceiverStats {
  std::int64_t accepted{0};
  std::int64_t malformed{0};     ///< wrong magic/version/length/CRC/flags, non-finite, bad quaternion
  std::int64_t oversized{0};     ///< larger than kPenDatagramSize
  std::int64_t out_of_order{0};  ///< sequence not newer than the last accepted (serial arithmetic)
  std::int64_t rate_dropped{0};  ///< valid but over max_accepted_per_poll
  std::int64_t total() const { return accepted + malformed + oversized + out_of_order + rate_dropped; }
};

/// What the receiver knows after the last poll.
struct LivePenState {
  bool has_sample{false};
  double receive_time{0.0};  ///< the `now` of the poll that received the newest datagram
  bool tracking{false};      ///< the tracker's flag in that datagram
  Eigen::Isometry3d X_PT{Eigen::Isometry3d::Identity()};
  PenTouch touch;            ///< last button press (rising edge), time = its poll's `now`
};

/// A non-blocking UDP socket receiving PenDatagram (pen_datagram.h). Binds `address`:`port`
/// (port 0 = an ephemeral port, see port()). Not thread-safe; one consumer.
class UdpPenReceiver {
 public:
  /// Throws std::runtime_error naming the address and errno text if the socket cannot be bound.
  UdpPenReceiver(const std::string& address = "127.0.0.1", std::uint16_t port = 0, UdpPenReceiverLimits limits = {});
  ~UdpPenReceiver();
  UdpPenReceiver(const UdpPenReceiver&) = delete;
  UdpPenReceiver& operator=(const UdpPenReceiver&) = delete;

  std::uint16_t port() const { return port_; }

  /// Reads what is pending (waiting up to wait_s for the first datagram; 0 = never block) and
  /// stamps it with `now` (the caller's clock, e.g. the context time, so tests need no wall clock).
  void Poll(double now, double wait_s = 0.0);

  const LivePenState& state() const { return state_; }
  const UdpPenReceiverStats& stats() const { return stats_; }

 private:
  int fd_{-1};
  std::uint16_t port_{0};
  UdpPenReceiverLimits limits_;
  LivePenState state_;
  UdpPenReceiverStats stats_;
  bool have_sequence_{false};
  std::uint32_t last_sequence_{0};
  bool last_button_{false};
  double tokens_{0.0};
  bool have_now_{false};
  double last_now_{0.0};
};

/// Sends datagrams to a receiver (the bridge side; also used by the sender example and tests).
class UdpPenSender {
 public:
  UdpPenSender(const std::string& address, std::uint16_t port);
  ~UdpPenSender();
  UdpPenSender(const UdpPenSender&) = delete;
  UdpPenSender& operator=(const UdpPenSender&) = delete;
  void Send(const PenDatagram& d);
  /// Raw bytes (tests send malformed and oversized datagrams).
  void SendBytes(const std::uint8_t* data, std::size_t size);

 private:
  int fd_{-1};
  std::string address_;
  std::uint16_t port_;
};

}  // namespace tracepick::tracepen
