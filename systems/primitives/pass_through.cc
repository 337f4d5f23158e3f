#include "tracepick/systems/primitives/pass_through.h"

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {

PassThrough::PassThrough(int size) : size_(size) {
  internal::CheckPositiveSize("PassThrough", "size", size);
  DeclareVectorInputPort("u", size);
  DeclareVectorOutputPort("y", size, &PassThrough::CalcY, {input_port_ticket(0)});
}

void PassThrough::CalcY(const Context& context, Eigen::VectorXd* y) const { *y = get_input_port(0).Eval(context); }

}  // namespace tracepick::systems
