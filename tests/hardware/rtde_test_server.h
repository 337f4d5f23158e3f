#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tracepick/plants/hardware/rtde_protocol.h"
#include "tracepick/plants/hardware/tcp_socket.h"

namespace tracepick::hardware::testing {

/// The server side of RTDE (public guide, protocol 2) on 127.0.0.1, ephemeral port: a thread
/// answers V, v, M, O, I, S, P and records input data packages; the test thread sends output
/// data packages (SendOutputs) or raw bytes whenever it wants, so the order of events is the
/// test's. Variables are known from `variables` (name -> type); others answer NOT_FOUND.
class RtdeTestServer {
 public:
  RtdeTestServer();
  ~RtdeTestServer();
  int port() const { return listener_.port(); }

  // Behaviour switches (set before the client connects or asks).
  std::map<std::string, RtdeType> variables;
  std::vector<std::string> in_use;            ///< input variables answered IN_USE
  bool accept_protocol = true;
  bool accept_start = true;
  std::uint32_t version[4] = {5, 11, 1, 108};  // e-Series-like
  /// Replaces the payload of the next O/I setup reply (for unexpected-reply tests).
  std::vector<std::uint8_t> next_setup_reply_override;
  bool override_setup_reply = false;
  bool ignore_requests = false;  ///< never answer (timeouts)

  /// Blocks until a client connected (timeout throws).
  void WaitForClient(double timeout_s = 5.0);
  /// Sends one data package of the output recipe (types checked).
  void SendOutputs(const std::vector<RtdeValue>& values);
  void SendRaw(const std::vector<std::uint8_t>& bytes);
  void SendText(const RtdeTextMessage& m);
  /// Closes the client connection (connection drop).
  void Drop();
  /// Waits until at least `count` input data packages arrived; returns them all.
  std::vector<std::vector<RtdeValue>> WaitForInputs(std::size_t count, double timeout_s = 5.0);
  /// Waits until an input package satisfying `match` arrived; returns all inputs up to and
  /// including it (empty on timeout).
  std::vector<std::vector<RtdeValue>> WaitForInput(const std::function<bool(const std::vector<RtdeValue>&)>& match,
                                                   double timeout_s = 5.0);
  /// WaitForInput of the driver's stop request (sequence register, field 6, = -1).
  std::vector<std::vector<RtdeValue>> WaitForStopRequest(double timeout_s = 5.0);
  std::vector<std::vector<RtdeValue>> inputs();
  std::size_t input_count();
  /// The newest input package once at least `count` arrived (empty on timeout): cheap per
  /// control step, unlike inputs(), which copies them all.
  std::vector<RtdeValue> WaitForInputCount(std::size_t count, double timeout_s = 5.0);
  std::vector<RtdeTextMessage> texts();
  std::vector<std::uint8_t> requests();  ///< package types received, in order
  RtdeRecipe output_recipe();
  RtdeRecipe input_recipe();
  double output_frequency();
  std::uint16_t requested_protocol();
  bool started();

 private:
  void Run();
  void Handle(const RtdePacket& p);
  void Reply(std::uint8_t type, const std::vector<std::uint8_t>& payload);
  RtdeRecipe MakeRecipe(std::uint8_t id, const std::string& names, bool input, std::vector<std::uint8_t>* reply);

  TcpListener listener_;
  TcpConnection connection_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  bool connected_ = false;
  RtdeRecipe output_recipe_, input_recipe_;
  double output_frequency_ = 0;
  std::uint16_t requested_protocol_ = 0;
  bool started_ = false;
  std::vector<std::vector<RtdeValue>> inputs_;
  std::vector<RtdeTextMessage> texts_;
  std::vector<std::uint8_t> requests_;
};

}  // namespace tracepick::hardware::testing
