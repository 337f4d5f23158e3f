#include "tracepick/systems/faults/pen_fault_injector.h"

#include <stdexcept>
#include <string>

#include "tracepick/common/random_generator.h"

namespace tracepick::faults {

PenFaultInjector::PenFaultInjector(double dropout_probability, std::uint64_t default_seed)
    : dropout_probability_(dropout_probability), default_seed_(default_seed) {
  if (!(dropout_probability >= 0.0 && dropout_probability <= 1.0)) {
    throw std::invalid_argument("PenFaultInjector: dropout_probability must be in [0, 1], got " +
                                std::to_string(dropout_probability));
  }
  DeclareAbstractInputPort(tracepen::pen_ports::kTouch, tracepen::PenTouch{});
  DeclareAbstractInputPort(tracepen::pen_ports::kTrackingValid, tracepen::PenTracking{});
  DeclareAbstractState(std::uint64_t{default_seed});
  DeclareAbstractOutputPort<tracepen::PenTouch>(
      tracepen::pen_ports::kTouch, tracepen::PenTouch{},
      [this](const systems::Context& context, tracepen::PenTouch* touch) {
        *touch = get_input_port(0).Eval<tracepen::PenTouch>(context);
      });
  DeclareAbstractOutputPort<tracepen::PenTracking>(
      tracepen::pen_ports::kTrackingValid, tracepen::PenTracking{},
      [this](const systems::Context& context, tracepen::PenTracking* tracking) {
        if (Dropped(context)) {
          *tracking = tracepen::PenTracking{false, "tracking dropout (injected)"};
        } else {
          *tracking = get_input_port(1).Eval<tracepen::PenTracking>(context);
        }
      });
}

void PenFaultInjector::SetDefaultState(const systems::Context&, systems::State* state) const {
  state->get_mutable_abstract_value<std::uint64_t>(0) = default_seed_;
}

void PenFaultInjector::SetRandomState(const systems::Context&, systems::State* state, RandomGenerator* generator) const {
  state->get_mutable_abstract_value<std::uint64_t>(0) = (*generator)();
}

bool PenFaultInjector::Dropped(const systems::Context& context) const {
  const auto& touch = get_input_port(0).Eval<tracepen::PenTouch>(context);
  if (touch.sequence == 0 || dropout_probability_ == 0.0) return false;
  RandomGenerator rng(DeriveSeed(context.get_abstract_state<std::uint64_t>(0), static_cast<std::uint64_t>(touch.sequence)));
  return rng.Uniform() < dropout_probability_;
}

}  // namespace tracepick::faults
