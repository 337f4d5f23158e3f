#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/systems/framework/system.h"
#include "tracepick/systems/tracepen/replay_pen_source.h"

namespace tracepick::tracepen {
class UdpPenReceiver;
}

namespace tracepick::hardware {

/// The `tracepen:` section of cell.yaml: where the pick diagram's pen source comes from.
struct TracePenConfig {
  std::string source{"none"};     ///< none | udp (live stream, tracepen/pen_datagram.h) | replay
  std::string address{"0.0.0.0"};  ///< udp: address to bind
  int port{0};                     ///< udp: port to bind (cell.yaml: required, 1-65535; 0: ephemeral)
  std::string replay;              ///< replay: CSV / JSON-lines recording (ReadPenRecording)
  std::string calibration;         ///< X_RP JSON of `tracepick calibrate tracepen` (required)
  double timeout{0.1};             ///< s without a sample: tracking invalid
  double poll_period{0.005};       ///< udp: s between receiver polls
};

/// Makes the pen source blocks of a TracePenConfig. The expensive and exclusive parts are done
/// once here, so every Make() after that is cheap and cannot fail on I/O: the calibration and
/// the recording are read, the UDP socket bound. One factory feeds the pick diagrams of all the
/// cycles of a run (a fresh block per diagram, one socket).
class PenSourceFactory {
 public:
  /// Throws std::invalid_argument for source none or a bad field, std::runtime_error naming the
  /// file (calibration, recording) or the address (socket) that failed.
  explicit PenSourceFactory(const TracePenConfig& config);
  ~PenSourceFactory();

  const TracePenConfig& config() const { return config_; }
  /// The tracker frame P in the robot base R (the calibration file's X_RP).
  const Eigen::Isometry3d& X_RP() const { return X_RP_; }
  /// A new ReplayPenSource or LivePenSource (ports X_PT, touch, tracking_valid).
  std::unique_ptr<systems::System> Make() const;
  /// udp: the bound port (useful with port 0 in tests); 0 otherwise.
  int bound_port() const;

 private:
  TracePenConfig config_;
  Eigen::Isometry3d X_RP_{Eigen::Isometry3d::Identity()};
  std::vector<tracepen::PenSample> samples_;
  std::shared_ptr<tracepen::UdpPenReceiver> receiver_;
};

}  // namespace tracepick::hardware
