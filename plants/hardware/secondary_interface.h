#pragma once

#include <memory>
#include <string>

#include "tracepick/plants/hardware/tcp_socket.h"

namespace tracepick::hardware {

/// Where URScript programs go (an interface so the driver is testable without a controller).
class ScriptSink {
 public:
  virtual ~ScriptSink() = default;
  /// Sends a whole program; throws on failure.
  virtual void SendScript(const std::string& program) = 0;
};

/// The UR secondary client interface (TCP 30002): a program sent there replaces the running one.
/// The controller also streams its own state packages to every client; they are read and
/// dropped so the socket never fills. Reconnects once when the connection was lost.
class SecondaryInterface final : public ScriptSink {
 public:
  SecondaryInterface(std::string host, int port = 30002, double timeout_s = 1.0);
  void SendScript(const std::string& program) override;

 private:
  void Drain();
  std::string host_;
  int port_;
  double timeout_s_;
  TcpConnection connection_;
};

}  // namespace tracepick::hardware
