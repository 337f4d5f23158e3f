#include "tracepick/examples/servo/mass_spring_damper_plant.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace tracepick::examples {
namespace {

constexpr const char* kClass = "MassSpringDamperPlant";

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

[[noreturn]] void ThrowBad(const std::string& problem) { throw std::logic_error(std::string(kClass) + ": " + problem); }

void CheckParameters(const MassSpringDamperParameters& p) {
  if (!(p.mass > 0.0) || !std::isfinite(p.mass)) ThrowBad("mass must be positive and finite, got " + Number(p.mass));
  if (!(p.stiffness >= 0.0) || !std::isfinite(p.stiffness)) {
    ThrowBad("stiffness must be finite and >= 0, got " + Number(p.stiffness));
  }
  if (!(p.damping >= 0.0) || !std::isfinite(p.damping)) {
    ThrowBad("damping must be finite and >= 0, got " + Number(p.damping));
  }
}

void CheckPeriod(double period) {
  if (!(period > 0.0) || !std::isfinite(period)) ThrowBad("the period must be positive and finite, got " + Number(period));
}

}  // namespace

MassSpringDamperPlant::MassSpringDamperPlant(const MassSpringDamperParameters& nominal, double period,
                                             const Eigen::Vector2d& initial_state, double relative_uncertainty)
    : nominal_(nominal), period_(period), initial_state_(initial_state), relative_uncertainty_(relative_uncertainty) {
  Discretize(nominal_, period_);  // validates the parameters and the period
  if (!initial_state_.allFinite()) {
    ThrowBad("the initial state must be finite, got [" + Number(initial_state_[0]) + ", " + Number(initial_state_[1]) +
             "]");
  }
  if (!(relative_uncertainty_ >= 0.0 && relative_uncertainty_ < 1.0)) {
    ThrowBad("the relative uncertainty must be in [0, 1), got " + Number(relative_uncertainty_));
  }

  DeclareVectorInputPort("force", 1);
  DeclareDiscreteState(Eigen::VectorXd(initial_state_));
  DeclareNumericParameter(Eigen::Vector3d(nominal_.mass, nominal_.stiffness, nominal_.damping));
  discretization_cache_ = DeclareCacheEntry<MassSpringDamperDiscretization>(
      "discretization", MassSpringDamperDiscretization{},
      [this](const systems::Context& context, MassSpringDamperDiscretization* value) {
        *value = Discretize(GetParameters(context), period_);
      },
      {all_parameters_ticket()});
  // State outputs: they depend on the discrete state only (no feedthrough from "force").
  DeclareVectorOutputPort("position", 1, &MassSpringDamperPlant::CalcPosition, {discrete_state_ticket()});
  DeclareVectorOutputPort("velocity", 1, &MassSpringDamperPlant::CalcVelocity, {discrete_state_ticket()});
  DeclarePeriodicDiscreteUpdateEvent(period_, 0.0, &MassSpringDamperPlant::Update);
}

MassSpringDamperDiscretization MassSpringDamperPlant::Discretize(const MassSpringDamperParameters& p, double period) {
  CheckParameters(p);
  CheckPeriod(period);
  // Augmented matrix [[A, B], [0, 0]] of x' = A x + B F, x = [x, v]; its exponential over one
  // period holds Ad (top left) and Bd (top right) of the force held constant over the period.
  Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
  augmented(0, 1) = 1.0;
  augmented(1, 0) = -p.stiffness / p.mass;
  augmented(1, 1) = -p.damping / p.mass;
  augmented(1, 2) = 1.0 / p.mass;
  const Eigen::Matrix3d exponential = (augmented * period).exp();
  MassSpringDamperDiscretization result;
  result.Ad = exponential.topLeftCorner<2, 2>();
  result.Bd = exponential.topRightCorner<2, 1>();
  if (!result.Ad.allFinite() || !result.Bd.allFinite()) {
    ThrowBad("the discretization is not finite for mass " + Number(p.mass) + ", stiffness " + Number(p.stiffness) +
             ", damping " + Number(p.damping) + " and period " + Number(period));
  }
  return result;
}

MassSpringDamperParameters MassSpringDamperPlant::GetParameters(const systems::Context& context) const {
  ValidateContext(context);
  const Eigen::VectorXd& p = context.get_numeric_parameter(0);
  return {p[kMassIndex], p[kStiffnessIndex], p[kDampingIndex]};
}

void MassSpringDamperPlant::SetParameters(systems::Context* context, const MassSpringDamperParameters& parameters) const {
  ValidateContext(*context);
  CheckParameters(parameters);
  context->get_mutable_numeric_parameter(0) = Eigen::Vector3d(parameters.mass, parameters.stiffness, parameters.damping);
}

void MassSpringDamperPlant::SetPositionAndVelocity(systems::Context* context, double position, double velocity) const {
  ValidateContext(*context);
  context->SetDiscreteState(Eigen::Vector2d(position, velocity));
}

const MassSpringDamperDiscretization& MassSpringDamperPlant::GetDiscretization(const systems::Context& context) const {
  return EvalCacheEntry<MassSpringDamperDiscretization>(context, discretization_cache_);
}

void MassSpringDamperPlant::SetRandomParameters(const systems::Context&, systems::Parameters* parameters,
                                                RandomGenerator* generator) const {
  if (relative_uncertainty_ == 0.0) return;
  Eigen::VectorXd& p = parameters->numeric.get_mutable_value(0);
  // Fixed draw order (mass, stiffness, damping): a trial is a pure function of its seed.
  for (int i : {kMassIndex, kStiffnessIndex, kDampingIndex}) {
    p[i] *= 1.0 + relative_uncertainty_ * (2.0 * generator->Uniform() - 1.0);
  }
}

void MassSpringDamperPlant::Update(const systems::Context& context, systems::DiscreteValues* next) const {
  const MassSpringDamperDiscretization& d = GetDiscretization(context);
  const Eigen::VectorXd& x = context.get_discrete_state();
  const double force = get_input_port(0).Eval(context)[0];
  Eigen::VectorXd& x_next = next->get_mutable_value(0);
  x_next[0] = d.Ad(0, 0) * x[0] + d.Ad(0, 1) * x[1] + d.Bd[0] * force;
  x_next[1] = d.Ad(1, 0) * x[0] + d.Ad(1, 1) * x[1] + d.Bd[1] * force;
}

void MassSpringDamperPlant::CalcPosition(const systems::Context& context, Eigen::VectorXd* position) const {
  (*position)[0] = context.get_discrete_state()[0];
}

void MassSpringDamperPlant::CalcVelocity(const systems::Context& context, Eigen::VectorXd* velocity) const {
  (*velocity)[0] = context.get_discrete_state()[1];
}

}  // namespace tracepick::examples
