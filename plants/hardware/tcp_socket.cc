#include "tracepick/plants/hardware/tcp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tracepick::hardware {
namespace {

std::string Errno() { return std::strerror(errno); }
int Millis(double s) { return s <= 0 ? 0 : static_cast<int>(s * 1000.0 + 0.999); }

}  // namespace

TcpConnection TcpConnection::Connect(const std::string& host, int port, double timeout_s) {
  const std::string peer = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res); rc != 0)
    throw TcpError("TCP: cannot resolve " + peer + ": " + gai_strerror(rc));
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    freeaddrinfo(res);
    throw TcpError("TCP: socket() failed for " + peer + ": " + Errno());
  }
  // Non-blocking connect so the timeout holds, then back to blocking.
  const int flags = fcntl(fd, F_GETFL, 0);
  fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  int rc = connect(fd, res->ai_addr, res->ai_addrlen);
  freeaddrinfo(res);
  if (rc < 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    rc = poll(&p, 1, Millis(timeout_s));
    if (rc == 0) {
      close(fd);
      throw TcpError("TCP: connecting to " + peer + " timed out after " + std::to_string(timeout_s) + " s");
    }
    int err = 0;
    socklen_t len = sizeof err;
    getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
    if (err != 0) {
      close(fd);
      throw TcpError("TCP: cannot connect to " + peer + ": " + std::strerror(err));
    }
  } else if (rc < 0) {
    const std::string e = Errno();
    close(fd);
    throw TcpError("TCP: cannot connect to " + peer + ": " + e);
  }
  fcntl(fd, F_SETFL, flags);
  int one = 1;  // small control packages must not wait for Nagle
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return TcpConnection(fd, peer);
}

TcpConnection& TcpConnection::operator=(TcpConnection&& o) noexcept {
  if (this != &o) {
    Close();
    fd_ = o.fd_;
    peer_ = std::move(o.peer_);
    o.fd_ = -1;
  }
  return *this;
}

void TcpConnection::SendAll(const void* data, std::size_t n) {
  if (fd_ < 0) throw TcpError("TCP: send to " + peer_ + " on a closed connection");
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = send(fd_, p, n, MSG_NOSIGNAL);
    if (k < 0) {
      if (errno == EINTR) continue;
      throw TcpError("TCP: send to " + peer_ + " failed: " + Errno());
    }
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

std::size_t TcpConnection::Receive(void* buffer, std::size_t capacity, double timeout_s) {
  if (fd_ < 0) throw TcpError("TCP: receive from " + peer_ + " on a closed connection");
  pollfd p{fd_, POLLIN, 0};
  int rc;
  do rc = poll(&p, 1, Millis(timeout_s));
  while (rc < 0 && errno == EINTR);
  if (rc < 0) throw TcpError("TCP: poll on " + peer_ + " failed: " + Errno());
  if (rc == 0) return 0;
  ssize_t k;
  do k = recv(fd_, buffer, capacity, 0);
  while (k < 0 && errno == EINTR);
  if (k < 0) throw TcpError("TCP: receive from " + peer_ + " failed: " + Errno());
  if (k == 0) throw TcpError("TCP: connection closed by " + peer_);
  return static_cast<std::size_t>(k);
}

void TcpConnection::Close() {
  if (fd_ >= 0) {
    shutdown(fd_, SHUT_RDWR);
    close(fd_);
    fd_ = -1;
  }
}

TcpListener::TcpListener(int port, const std::string& address) {
  fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw TcpError("TCP: socket() failed: " + Errno());
  int one = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    Close();
    throw TcpError("TCP: bad listen address '" + address + "'");
  }
  if (bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0 || listen(fd_, 4) < 0) {
    const std::string e = Errno();
    Close();
    throw TcpError("TCP: cannot listen on " + address + ":" + std::to_string(port) + ": " + e);
  }
  socklen_t len = sizeof a;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

TcpListener::~TcpListener() { Close(); }

void TcpListener::Close() {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
}

TcpConnection TcpListener::Accept(double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, Millis(timeout_s)) <= 0)
    throw TcpError("TCP: no client connected to port " + std::to_string(port_) + " within " +
                   std::to_string(timeout_s) + " s");
  const int fd = accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) throw TcpError("TCP: accept on port " + std::to_string(port_) + " failed: " + Errno());
  int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return TcpConnection(fd, "client of port " + std::to_string(port_));
}

}  // namespace tracepick::hardware
