#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tracepick/plants/hardware/rtde_protocol.h"
#include "tracepick/plants/hardware/tcp_socket.h"

namespace tracepick::hardware {

struct UrControlVersion {
  std::uint32_t major{0}, minor{0}, bugfix{0}, build{0};
};

/// RTDE client (UR controller port 30004). Requests are synchronous: each waits up to
/// `timeout_s` for its reply. Data packages and text messages that arrive while waiting are kept
/// (the newest data package; all text messages); any other package where a reply is expected is
/// a protocol error. Every failure, including a dropped connection, throws RtdeError.
class RtdeClient {
 public:
  RtdeClient(const std::string& host, int port, double timeout_s = 1.0, std::size_t max_package_size = 4096);

  /// 'V': asks for protocol `version` (2 for this client); returns whether the server accepted.
  bool RequestProtocolVersion(std::uint16_t version = 2);
  /// 'v'.
  UrControlVersion GetUrControlVersion();
  /// 'M' to the controller's log.
  void SendTextMessage(const RtdeTextMessage& message);
  /// 'O': output recipe at `frequency_hz`; throws naming the variables the server did not find
  /// (NOT_FOUND) and for a reply whose type list does not match the request.
  RtdeRecipe SetupOutputs(const std::vector<std::string>& names, double frequency_hz);
  /// 'I': input recipe; throws naming NOT_FOUND / IN_USE variables.
  RtdeRecipe SetupInputs(const std::vector<std::string>& names);
  /// 'S' / 'P': throws when the server refuses.
  void Start();
  void Pause();
  /// 'U' to the server with an input recipe's values (types checked).
  void SendInputs(const RtdeRecipe& recipe, const std::vector<RtdeValue>& values);
  /// The next output data package of the output recipe: waits up to wait_s for the first one,
  /// then takes whatever else is already buffered and returns the newest (older ones are
  /// stale). nullopt when none came in wait_s.
  std::optional<std::vector<RtdeValue>> ReceiveOutputs(double wait_s);
  /// Text messages the server sent so far (and forgets them).
  std::vector<RtdeTextMessage> TakeTextMessages();
  /// Data packages received so far (for statistics).
  std::uint64_t packages_received() const { return packages_received_; }
  bool is_open() const { return connection_.is_open(); }
  void Close() { connection_.Close(); }

 private:
  void Send(std::uint8_t type, const std::vector<std::uint8_t>& payload);
  // Reads once (up to wait_s) and handles complete packages; returns a reply of `reply_type`.
  std::optional<RtdePacket> Pump(double wait_s, std::uint8_t reply_type);
  RtdePacket AwaitReply(std::uint8_t type);
  void HandleAsync(RtdePacket&& p);
  RtdeRecipe CheckSetupReply(const RtdePacket& reply, const std::vector<std::string>& names, const char* what);

  std::string peer_;
  double timeout_s_;
  TcpConnection connection_;
  RtdePacketFramer framer_;
  std::optional<RtdeRecipe> output_recipe_;
  std::optional<std::vector<std::uint8_t>> latest_output_;
  std::vector<RtdeTextMessage> messages_;
  std::uint64_t packages_received_ = 0;
};

}  // namespace tracepick::hardware
