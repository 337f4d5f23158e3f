#include "tracepick/plants/hardware/secondary_interface.h"

namespace tracepick::hardware {

SecondaryInterface::SecondaryInterface(std::string host, int port, double timeout_s)
    : host_(std::move(host)), port_(port), timeout_s_(timeout_s) {}

void SecondaryInterface::Drain() {
  char buffer[4096];
  while (connection_.is_open() && connection_.Receive(buffer, sizeof buffer, 0.0) > 0) {
  }
}

void SecondaryInterface::SendScript(const std::string& program) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      if (!connection_.is_open()) connection_ = TcpConnection::Connect(host_, port_, timeout_s_);
      Drain();
      connection_.SendAll(program);
      return;
    } catch (const TcpError& e) {
      connection_.Close();
      if (attempt == 1) throw TcpError(std::string("UR secondary interface: ") + e.what());
    }
  }
}

}  // namespace tracepick::hardware
