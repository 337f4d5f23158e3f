#include "tracepick/systems/primitives/adder.h"

#include <string>

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {

Adder::Adder(int num_inputs, int size) : size_(size) {
  internal::CheckPositiveSize("Adder", "the number of inputs", num_inputs);
  internal::CheckPositiveSize("Adder", "size", size);
  for (int i = 0; i < num_inputs; ++i) DeclareVectorInputPort("u" + std::to_string(i), size);
  DeclareVectorOutputPort("y", size, &Adder::CalcY, {all_input_ports_ticket()});
}

void Adder::CalcY(const Context& context, Eigen::VectorXd* y) const {
  *y = get_input_port(0).Eval(context);
  for (int i = 1; i < num_input_ports(); ++i) *y += get_input_port(i).Eval(context);
}

}  // namespace tracepick::systems
