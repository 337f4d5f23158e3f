#include "tracepick/systems/tracepen/live_pen_source.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tracepick::tracepen {
namespace {
// The state: what the receiver knew at the last poll, and the time of that poll.
struct Snapshot {
  LivePenState pen;
  double poll_time{0.0};
};
}  // namespace

LivePenSource::LivePenSource(std::shared_ptr<UdpPenReceiver> receiver, double poll_period, double timeout_s)
    : receiver_(std::move(receiver)), timeout_s_(timeout_s) {
  if (!receiver_) throw std::invalid_argument("LivePenSource: the receiver is null");
  if (!(poll_period > 0.0) || !std::isfinite(poll_period)) {
    throw std::invalid_argument("LivePenSource: poll_period must be positive, got " + std::to_string(poll_period));
  }
  if (!(timeout_s > 0.0)) throw std::invalid_argument("LivePenSource: timeout_s must be positive, got " + std::to_string(timeout_s));
  DeclareAbstractState(Snapshot{});
  DeclareAbstractOutputPort(pen_ports::kXPT, &LivePenSource::CalcXPT, {abstract_state_ticket()});
  DeclareAbstractOutputPort(pen_ports::kTouch, &LivePenSource::CalcTouch, {abstract_state_ticket()});
  DeclareAbstractOutputPort(pen_ports::kTrackingValid, &LivePenSource::CalcTracking, {abstract_state_ticket()});
  DeclarePeriodicUnrestrictedUpdateEvent(poll_period, 0.0, &LivePenSource::Update);
}

void LivePenSource::Update(const systems::Context& context, systems::State* next) const {
  receiver_->Poll(context.get_time());
  Snapshot& s = next->get_mutable_abstract_value<Snapshot>(0);
  s.pen = receiver_->state();
  s.poll_time = context.get_time();
}

void LivePenSource::CalcXPT(const systems::Context& context, Eigen::Isometry3d* X_PT) const {
  *X_PT = context.get_abstract_state<Snapshot>(0).pen.X_PT;
}

void LivePenSource::CalcTouch(const systems::Context& context, PenTouch* touch) const {
  *touch = context.get_abstract_state<Snapshot>(0).pen.touch;
}

void LivePenSource::CalcTracking(const systems::Context& context, PenTracking* tracking) const {
  const Snapshot& s = context.get_abstract_state<Snapshot>(0);
  if (!s.pen.has_sample) {
    *tracking = {false, "live: no valid datagram received yet"};
  } else if (s.poll_time - s.pen.receive_time > timeout_s_) {
    *tracking = {false, "live: timeout, no datagram for " + std::to_string(s.poll_time - s.pen.receive_time) +
                            " s (limit " + std::to_string(timeout_s_) + " s)"};
  } else if (!s.pen.tracking) {
    *tracking = {false, "live: the tracker reports tracking lost"};
  } else {
    *tracking = {true, "ok"};
  }
}

}  // namespace tracepick::tracepen
