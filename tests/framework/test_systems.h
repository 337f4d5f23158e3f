#pragma once

// Small blocks used by the framework tests (the primitives library is tested separately).

#include <atomic>
#include <string>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems::test {

/// y = k * u; counts calc calls in *calls (test instrumentation only).
class CountingGain final : public LeafSystem {
 public:
  CountingGain(double k, int size, std::atomic<int>* calls = nullptr, bool narrow_prerequisites = true)
      : k_(k), calls_(calls) {
    DeclareVectorInputPort("u", size);
    if (narrow_prerequisites) {
      DeclareVectorOutputPort("y", size, &CountingGain::CalcY, {input_port_ticket(0)});
    } else {
      DeclareVectorOutputPort("y", size, &CountingGain::CalcY);
    }
  }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const {
    if (calls_ != nullptr) ++*calls_;
    *y = k_ * get_input_port(0).Eval(context);
  }
  double k_;
  std::atomic<int>* calls_;
};

/// x[n+1] = x[n] + u[n] every `period`; y = x (no feedthrough).
class Accumulator final : public LeafSystem {
 public:
  explicit Accumulator(int size, double period = 0.1, double offset = 0.0) {
    DeclareVectorInputPort("u", size);
    DeclareDiscreteState(size);
    DeclareStateOutputPort("y", 0);
    DeclarePeriodicDiscreteUpdateEvent(period, offset, &Accumulator::Update);
  }

 private:
  void Update(const Context& context, DiscreteValues* next) const {
    next->get_mutable_value(0) += get_input_port(0).Eval(context);
  }
};

/// A constant vector source without inputs.
class Constant final : public LeafSystem {
 public:
  explicit Constant(const Eigen::VectorXd& value) : value_(value) {
    DeclareVectorOutputPort(
        "y", static_cast<int>(value.size()), [this](const Context&, Eigen::VectorXd* y) { *y = value_; },
        {nothing_ticket()});
  }

 private:
  Eigen::VectorXd value_;
};

/// Abstract ports: appends a suffix to an input string.
class Suffixer final : public LeafSystem {
 public:
  explicit Suffixer(std::string suffix) : suffix_(std::move(suffix)) {
    DeclareAbstractInputPort<std::string>("text");
    DeclareAbstractOutputPort("text", &Suffixer::Calc, {input_port_ticket(0)});
  }

 private:
  void Calc(const Context& context, std::string* out) const {
    *out = get_input_port(0).Eval<std::string>(context) + suffix_;
  }
  std::string suffix_;
};

/// y = u0 + u1 (two vector inputs, the second optional).
class OptionalAdder final : public LeafSystem {
 public:
  explicit OptionalAdder(int size) {
    DeclareVectorInputPort("a", size);
    DeclareVectorInputPort("b", size, InputPortOptions{false});
    DeclareVectorOutputPort("y", size, &OptionalAdder::Calc);
  }

 private:
  void Calc(const Context& context, Eigen::VectorXd* y) const {
    *y = get_input_port(0).Eval(context);
    if (get_input_port(1).HasValue(context)) *y += get_input_port(1).Eval(context);
  }
};

}  // namespace tracepick::systems::test
