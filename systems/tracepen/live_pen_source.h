#pragma once

#include <memory>

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/tracepen/pen_types.h"
#include "tracepick/systems/tracepen/udp_pen_receiver.h"

namespace tracepick::tracepen {

/// The live TracePen stream as a block:
///
///   ┌────────────────┐ ──▶ X_PT (Eigen::Isometry3d): newest accepted datagram's pose
///   │ LivePenSource  │ ──▶ touch (PenTouch): last button press
///   └────────────────┘ ──▶ tracking_valid (PenTracking): false before the first datagram, when
///                          the tracker's flag is off, or when none came for timeout_s
///
/// Every poll_period s an unrestricted update polls the receiver (stamping with the context
/// time) and copies what it knows into the abstract state; the outputs read the state only. The
/// socket lives outside the context (it is I/O), so use one context per receiver.
class LivePenSource final : public systems::LeafSystem {
 public:
  /// Throws std::invalid_argument for a null receiver or a period / timeout not positive.
  LivePenSource(std::shared_ptr<UdpPenReceiver> receiver, double poll_period = 0.005, double timeout_s = 0.1);

 private:
  void Update(const systems::Context& context, systems::State* next) const;
  void CalcXPT(const systems::Context& context, Eigen::Isometry3d* X_PT) const;
  void CalcTouch(const systems::Context& context, PenTouch* touch) const;
  void CalcTracking(const systems::Context& context, PenTracking* tracking) const;

  std::shared_ptr<UdpPenReceiver> receiver_;
  double timeout_s_;
};

}  // namespace tracepick::tracepen
