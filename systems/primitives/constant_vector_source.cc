#include "tracepick/systems/primitives/constant_vector_source.h"

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {

ConstantVectorSource::ConstantVectorSource(const Eigen::VectorXd& value) : value_(value) {
  internal::CheckPositiveSize("ConstantVectorSource", "the value size", static_cast<int>(value.size()));
  DeclareVectorOutputPort("y", static_cast<int>(value_.size()), &ConstantVectorSource::CalcY, {nothing_ticket()});
}

void ConstantVectorSource::CalcY(const Context&, Eigen::VectorXd* y) const { *y = value_; }

}  // namespace tracepick::systems
