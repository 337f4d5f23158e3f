#include "tracepick/systems/primitives/gain.h"

#include <cmath>
#include <string>

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {
namespace {

// Checked before delegating, so the message names the arguments the caller gave.
Eigen::VectorXd CheckedConstant(double k, int size) {
  internal::CheckPositiveSize("Gain", "size", size);
  if (!std::isfinite(k)) internal::ThrowBadArgument("Gain", "the gain must be finite, got " + internal::NumberText(k));
  return Eigen::VectorXd::Constant(size, k);
}

}  // namespace

Gain::Gain(double k, int size) : Gain(CheckedConstant(k, size)) {}

Gain::Gain(const Eigen::VectorXd& k) : k_(k) {
  internal::CheckPositiveSize("Gain", "the gain vector size", size());
  for (Eigen::Index i = 0; i < k_.size(); ++i) {
    if (!std::isfinite(k_[i])) {
      internal::ThrowBadArgument("Gain", "gain element " + std::to_string(i) + " must be finite, got " +
                                             internal::NumberText(k_[i]));
    }
  }
  DeclareVectorInputPort("u", size());
  DeclareVectorOutputPort("y", size(), &Gain::CalcY, {input_port_ticket(0)});
}

void Gain::CalcY(const Context& context, Eigen::VectorXd* y) const {
  *y = k_.cwiseProduct(get_input_port(0).Eval(context));
}

}  // namespace tracepick::systems
