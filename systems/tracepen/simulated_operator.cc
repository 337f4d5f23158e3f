#include "tracepick/systems/tracepen/simulated_operator.h"

#include <cmath>
#include <stdexcept>

#include "tracepick/plants/plant_ports.h"

namespace tracepick::tracepen {

SimulatedOperator::SimulatedOperator(OperatorConfig config, std::map<std::string, TriangleMesh> meshes,
                                     double update_period, std::uint64_t default_seed)
    : model_(std::move(config), std::move(meshes)), default_seed_(default_seed) {
  if (!(update_period > 0.0) || !std::isfinite(update_period)) {
    throw std::invalid_argument("SimulatedOperator: update_period must be positive and finite, got " +
                                std::to_string(update_period));
  }
  DeclareAbstractInputPort(plants::port_names::kCheatPartPoses, plants::PartPoses{});
  DeclareAbstractInputPort("touch_request", std::int64_t{0}, systems::InputPortOptions{false});
  State initial;
  initial.rng = RandomGenerator(default_seed);
  DeclareAbstractState(initial);
  DeclareAbstractOutputPort(pen_ports::kXPT, &SimulatedOperator::CalcXPT, {abstract_state_ticket()});
  DeclareAbstractOutputPort(pen_ports::kTouch, &SimulatedOperator::CalcTouch, {abstract_state_ticket()});
  DeclareAbstractOutputPort(pen_ports::kTrackingValid, &SimulatedOperator::CalcTracking, {abstract_state_ticket()});
  DeclareAbstractOutputPort("cheat_touch", &SimulatedOperator::CalcCheat, {abstract_state_ticket()});
  DeclarePeriodicUnrestrictedUpdateEvent(update_period, 0.0, &SimulatedOperator::Update);
}

void SimulatedOperator::SetDefaultState(const systems::Context&, systems::State* state) const {
  State s;
  s.rng = RandomGenerator(default_seed_);
  state->get_mutable_abstract_value<State>(0) = s;
}

void SimulatedOperator::SetRandomState(const systems::Context&, systems::State* state, RandomGenerator* generator) const {
  State s;
  s.rng = RandomGenerator((*generator)());
  state->get_mutable_abstract_value<State>(0) = s;
}

void SimulatedOperator::Update(const systems::Context& context, systems::State* next) const {
  State& s = next->get_mutable_abstract_value<State>(0);
  const double t = context.get_time();
  const auto& request_port = get_input_port(1);
  const std::int64_t request = request_port.HasValue(context) ? request_port.Eval<std::int64_t>(context) : 1;
  if (!s.pending && request > s.handled_request) {
    s.pending = true;
    s.handled_request = request;
    s.due_time = t + model_.config().reaction_time_s + model_.config().touch_time_s;
  }
  // Tolerance: periodic update times are k * period in floating point.
  if (s.pending && t >= s.due_time - 1e-9) {
    s.pending = false;
    const auto& parts = get_input_port(0).Eval<plants::PartPoses>(context);
    s.last = model_.Touch(parts, &s.rng);
    if (s.last.ok) {
      s.X_PT = s.last.X_PT;
      s.touch = PenTouch{s.touch.sequence + 1, t, s.last.X_PT};
      s.tracking = PenTracking{true, "ok"};
    } else {
      s.tracking = PenTracking{false, "simulated operator: " + s.last.reason};
    }
  }
}

void SimulatedOperator::CalcXPT(const systems::Context& context, Eigen::Isometry3d* X_PT) const {
  *X_PT = context.get_abstract_state<State>(0).X_PT;
}
void SimulatedOperator::CalcTouch(const systems::Context& context, PenTouch* touch) const {
  *touch = context.get_abstract_state<State>(0).touch;
}
void SimulatedOperator::CalcTracking(const systems::Context& context, PenTracking* tracking) const {
  *tracking = context.get_abstract_state<State>(0).tracking;
}
void SimulatedOperator::CalcCheat(const systems::Context& context, TouchSample* sample) const {
  *sample = context.get_abstract_state<State>(0).last;
}

}  // namespace tracepick::tracepen
