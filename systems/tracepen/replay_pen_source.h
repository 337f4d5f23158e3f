#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::tracepen {

/// One recorded pen sample.
struct PenSample {
  double time{0.0};  ///< s, recording clock (replayed as the context time)
  Eigen::Isometry3d X_PT{Eigen::Isometry3d::Identity()};
  bool button{false};
  bool valid{true};  ///< the tracker's own tracking flag
};

/// Reads a recording. Two formats, told apart by the first non-blank character:
/// - CSV with a header naming t,x,y,z,qw,qx,qy,qz and optionally button,valid (0/1), any order;
/// - JSON lines: {"t": s, "p": [x, y, z], "q": [w, x, y, z], "button": bool, "valid": bool}.
/// Positions in m in P; quaternions in the order w, x, y, z (normalized; |q| must be within 1e-3
/// of 1). Times must increase strictly. Throws std::runtime_error naming file, line and field.
std::vector<PenSample> ReadPenRecording(const std::string& path);

/// Replays a recording against the context time (a pure function of time: no state, no events):
///
///   ┌──────────────────┐ ──▶ X_PT (Eigen::Isometry3d): the last sample at or before t
///   │ ReplayPenSource  │ ──▶ touch (PenTouch): the last button press (rising edge) at or before t
///   └──────────────────┘ ──▶ tracking_valid (PenTracking): false before the first sample, when the
///                            sample's own flag is false, or when the last sample is older than timeout_s
class ReplayPenSource final : public systems::LeafSystem {
 public:
  /// Throws std::invalid_argument for no samples, non-increasing times or timeout_s <= 0.
  ReplayPenSource(std::vector<PenSample> samples, double timeout_s = 0.1);

  const std::vector<PenSample>& samples() const { return samples_; }

 private:
  /// Index of the last sample with time <= t, or -1.
  int Find(double t) const;
  void CalcXPT(const systems::Context& context, Eigen::Isometry3d* X_PT) const;
  void CalcTouch(const systems::Context& context, PenTouch* touch) const;
  void CalcTracking(const systems::Context& context, PenTracking* tracking) const;

  std::vector<PenSample> samples_;
  std::vector<std::int64_t> presses_;  // presses_[i]: rising edges in samples [0, i]
  double timeout_s_;
};

}  // namespace tracepick::tracepen
