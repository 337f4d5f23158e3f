#include "tracepick/plants/hardware/tracepen_config.h"

#include <stdexcept>

#include "tracepick/perception/calibration/calibration_files.h"
#include "tracepick/systems/tracepen/live_pen_source.h"
#include "tracepick/systems/tracepen/udp_pen_receiver.h"

namespace tracepick::hardware {

PenSourceFactory::PenSourceFactory(const TracePenConfig& config) : config_(config) {
  const std::string& s = config_.source;
  if (s == "none") throw std::invalid_argument("tracepen.source: none (the pick diagram needs a pen source: udp or replay)");
  if (s != "udp" && s != "replay") throw std::invalid_argument("tracepen.source: '" + s + "' is not none, udp or replay");
  if (config_.calibration.empty())
    throw std::invalid_argument("tracepen.calibration: missing (the X_RP JSON of `tracepick calibrate tracepen`)");
  if (!(config_.timeout > 0)) throw std::invalid_argument("tracepen.timeout: " + std::to_string(config_.timeout) + " must be > 0");
  X_RP_ = perception::ReadPoseJson(config_.calibration, "X_RP");
  if (s == "replay") {
    if (config_.replay.empty()) throw std::invalid_argument("tracepen.replay: missing (the pen recording)");
    samples_ = tracepen::ReadPenRecording(config_.replay);
    if (samples_.empty()) throw std::runtime_error(config_.replay + ": the pen recording has no samples");
  } else {
    // 0 (an ephemeral port, see bound_port) is for tests; cell.yaml requires 1-65535.
    if (config_.port < 0 || config_.port > 65535)
      throw std::invalid_argument("tracepen.port: " + std::to_string(config_.port) + " is not a UDP port (0-65535)");
    if (!(config_.poll_period > 0))
      throw std::invalid_argument("tracepen.poll_period: " + std::to_string(config_.poll_period) + " must be > 0");
    receiver_ = std::make_shared<tracepen::UdpPenReceiver>(config_.address, static_cast<std::uint16_t>(config_.port));
  }
}

PenSourceFactory::~PenSourceFactory() = default;

std::unique_ptr<systems::System> PenSourceFactory::Make() const {
  if (receiver_) return std::make_unique<tracepen::LivePenSource>(receiver_, config_.poll_period, config_.timeout);
  return std::make_unique<tracepen::ReplayPenSource>(samples_, config_.timeout);
}

int PenSourceFactory::bound_port() const { return receiver_ ? receiver_->port() : 0; }

}  // namespace tracepick::hardware
