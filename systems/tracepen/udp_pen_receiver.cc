#include "tracepick/systems/tracepen/udp_pen_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace tracepick::tracepen {
namespace {

sockaddr_in MakeAddress(const std::string& who, const std::string& address, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error(who + ": '" + address + "' is not an IPv4 address");
  }
  return a;
}

}  // namespace

UdpPenReceiver::UdpPenReceiver(const std::string& address, std::uint16_t port, UdpPenReceiverLimits limits)
    : limits_(limits) {
  if (limits.burst < 1 || limits.max_read_per_poll < 1 || !(limits.max_rate_hz > 0.0)) {
    throw std::invalid_argument("UdpPenReceiver: burst and max_read_per_poll must be >= 1 and max_rate_hz > 0");
  }
  tokens_ = limits.burst;
  const sockaddr_in a = MakeAddress("UdpPenReceiver", address, port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("UdpPenReceiver: socket(): ") + std::strerror(errno));
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &limits.receive_buffer_bytes, sizeof(int));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("UdpPenReceiver: cannot bind " + address + ":" + std::to_string(port) + ": " + why);
  }
  sockaddr_in bound{};
  socklen_t len = sizeof(bound);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  port_ = ntohs(bound.sin_port);
}

UdpPenReceiver::~UdpPenReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpPenReceiver::Poll(double now, double wait_s) {
  if (wait_s > 0.0) {
    fd_set set;
    FD_ZERO(&set);
    FD_SET(fd_, &set);
    timeval tv{static_cast<time_t>(wait_s), static_cast<suseconds_t>(std::fmod(wait_s, 1.0) * 1e6)};
    ::select(fd_ + 1, &set, nullptr, nullptr, &tv);
  }
  // Refill the bucket for the time since the last poll (time going backwards refills nothing).
  if (have_now_ && now > last_now_) {
    tokens_ = std::min<double>(limits_.burst, tokens_ + limits_.max_rate_hz * (now - last_now_));
  }
  if (!have_now_ || now > last_now_) last_now_ = now;
  have_now_ = true;
  std::uint8_t buffer[2048];
  for (int read = 0; read < limits_.max_read_per_poll; ++read) {
    // MSG_TRUNC: the return value is the datagram's real size, so an oversized one is recognised.
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), MSG_DONTWAIT | MSG_TRUNC);
    if (n < 0) break;  // EAGAIN: nothing more pending (other errors: try again next poll)
    if (static_cast<std::size_t>(n) > kPenDatagramSize) {
      ++stats_.oversized;
      continue;
    }
    const auto d = DecodePenDatagram(buffer, static_cast<std::size_t>(n));
    if (!d) {
      ++stats_.malformed;
      continue;
    }
    if (have_sequence_ && static_cast<std::int32_t>(d->sequence - last_sequence_) <= 0) {
      ++stats_.out_of_order;
      continue;
    }
    if (tokens_ < 1.0) {
      ++stats_.rate_dropped;
      continue;
    }
    tokens_ -= 1.0;
    ++stats_.accepted;
    have_sequence_ = true;
    last_sequence_ = d->sequence;
    state_.has_sample = true;
    state_.receive_time = now;
    state_.tracking = d->tracking;
    state_.X_PT = Eigen::Isometry3d::Identity();
    state_.X_PT.linear() = d->q_PT.toRotationMatrix();
    state_.X_PT.translation() = d->p_PT;
    if (d->button && !last_button_) state_.touch = PenTouch{state_.touch.sequence + 1, now, state_.X_PT};
    last_button_ = d->button;
  }
}

UdpPenSender::UdpPenSender(const std::string& address, std::uint16_t port) : address_(address), port_(port) {
  MakeAddress("UdpPenSender", address, port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("UdpPenSender: socket(): ") + std::strerror(errno));
}

UdpPenSender::~UdpPenSender() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpPenSender::Send(const PenDatagram& d) {
  const PenDatagramBytes b = EncodePenDatagram(d);
  SendBytes(b.data(), b.size());
}

void UdpPenSender::SendBytes(const std::uint8_t* data, std::size_t size) {
  const sockaddr_in a = MakeAddress("UdpPenSender", address_, port_);
  if (::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) < 0) {
    throw std::runtime_error("UdpPenSender: sendto " + address_ + ":" + std::to_string(port_) + ": " +
                             std::strerror(errno));
  }
}

}  // namespace tracepick::tracepen
