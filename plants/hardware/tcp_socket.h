#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

/// Minimal blocking TCP (POSIX) for the UR interfaces and the loopback test peers: connect with a
/// timeout, send everything, receive with a timeout. Errors throw TcpError naming the peer.
namespace tracepick::hardware {

class TcpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TcpConnection {
 public:
  TcpConnection() = default;
  /// Connects to host:port (IPv4 dotted or a name), giving up after timeout_s.
  static TcpConnection Connect(const std::string& host, int port, double timeout_s);
  explicit TcpConnection(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {}
  ~TcpConnection() { Close(); }
  TcpConnection(TcpConnection&& o) noexcept : fd_(o.fd_), peer_(std::move(o.peer_)) { o.fd_ = -1; }
  TcpConnection& operator=(TcpConnection&& o) noexcept;
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  bool is_open() const { return fd_ >= 0; }
  const std::string& peer() const { return peer_; }
  void SendAll(const void* data, std::size_t n);
  void SendAll(const std::string& s) { SendAll(s.data(), s.size()); }
  /// Waits up to timeout_s (0: just poll) for data; returns the bytes read, 0 on timeout.
  /// Throws TcpError when the peer closed the connection or on a socket error.
  std::size_t Receive(void* buffer, std::size_t capacity, double timeout_s);
  /// Shuts down and closes (idempotent).
  void Close();

 private:
  int fd_ = -1;
  std::string peer_;
};

/// Listens on 127.0.0.1 (port 0: an ephemeral port) for the loopback peers.
class TcpListener {
 public:
  explicit TcpListener(int port = 0, const std::string& address = "127.0.0.1");
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  int port() const { return port_; }
  /// Waits up to timeout_s for a client; throws TcpError on timeout.
  TcpConnection Accept(double timeout_s);
  void Close();

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace tracepick::hardware
