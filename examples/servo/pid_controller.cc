#include "tracepick/examples/servo/pid_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tracepick::examples {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

void CheckNonNegative(const char* what, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::logic_error(std::string("PidController: ") + what + " must be finite and >= 0, got " + Number(value));
  }
}

}  // namespace

PidController::PidController(const PidGains& gains, double period, double u_max)
    : gains_(gains), period_(period), u_max_(u_max) {
  CheckNonNegative("kp", gains.kp);
  CheckNonNegative("ki", gains.ki);
  CheckNonNegative("kd", gains.kd);
  CheckNonNegative("the derivative filter time constant", gains.derivative_filter_s);
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::logic_error("PidController: the period must be positive and finite, got " + Number(period));
  }
  if (!(u_max > 0.0)) {
    throw std::logic_error("PidController: u_max must be positive (infinity for no saturation), got " + Number(u_max));
  }
  DeclareVectorInputPort("setpoint", 1);
  DeclareVectorInputPort("measurement", 1);
  DeclareDiscreteState(kStateSize);
  // The output is the command held in the state: no feedthrough from either input.
  DeclareVectorOutputPort(
      "command", 1, [](const systems::Context& context, Eigen::VectorXd* y) {
        (*y)[0] = context.get_discrete_state()[kCommand];
      },
      {discrete_state_ticket()});
  DeclarePeriodicDiscreteUpdateEvent(period_, 0.0, &PidController::Update);
}

double PidController::GetIntegral(const systems::Context& context) const {
  ValidateContext(context);
  return context.get_discrete_state()[kIntegral];
}

void PidController::Update(const systems::Context& context, systems::DiscreteValues* next) const {
  const Eigen::VectorXd& s = context.get_discrete_state();
  const double setpoint = get_input_port(0).Eval(context)[0];
  const double y = get_input_port(1).Eval(context)[0];
  const double h = period_;
  const double error = setpoint - y;

  // Derivative of −y (not of the error): setpoint steps do not kick it.
  const double dy = s[kPrimed] != 0.0 ? y - s[kPreviousMeasurement] : 0.0;
  const double tf = gains_.derivative_filter_s;
  const double derivative = (tf / (tf + h)) * s[kDerivative] - gains_.kd * dy / (tf + h);

  // Conditional integration: hold the integral while the command (with the integral so far) is
  // at the limit and the error would push it further out; otherwise integrate.
  const double unclamped = gains_.kp * error + gains_.ki * s[kIntegral] + derivative;
  const bool winding_up = std::abs(unclamped) >= u_max_ && error * unclamped > 0.0;
  const double integral = winding_up ? s[kIntegral] : s[kIntegral] + error * h;
  const double command = std::clamp(gains_.kp * error + gains_.ki * integral + derivative, -u_max_, u_max_);

  Eigen::VectorXd& out = next->get_mutable_value(0);
  out[kIntegral] = integral;
  out[kPreviousMeasurement] = y;
  out[kDerivative] = derivative;
  out[kCommand] = command;
  out[kPrimed] = 1.0;
}

}  // namespace tracepick::examples
