#include "tracepick/systems/primitives/zero_order_hold.h"

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {
namespace {

// Checked before delegating, so the message names the size the caller gave.
Eigen::VectorXd CheckedZeros(int size) {
  internal::CheckPositiveSize("ZeroOrderHold", "size", size);
  return Eigen::VectorXd::Zero(size);
}

}  // namespace

ZeroOrderHold::ZeroOrderHold(double period, int size, double offset)
    : ZeroOrderHold(period, CheckedZeros(size), offset) {}

ZeroOrderHold::ZeroOrderHold(double period, const Eigen::VectorXd& initial_value, double offset)
    : period_(period), offset_(offset), initial_value_(initial_value) {
  internal::CheckPeriod("ZeroOrderHold", "the period", period);
  internal::CheckOffset("ZeroOrderHold", offset);
  internal::CheckPositiveSize("ZeroOrderHold", "the initial value size", size());
  DeclareVectorInputPort("u", size());
  DeclareDiscreteState(initial_value_);
  DeclareStateOutputPort("y", 0);
  DeclarePeriodicDiscreteUpdateEvent(period_, offset_, &ZeroOrderHold::Sample);
}

void ZeroOrderHold::Sample(const Context& context, DiscreteValues* next) const {
  next->get_mutable_value(0) = get_input_port(0).Eval(context);
}

}  // namespace tracepick::systems
