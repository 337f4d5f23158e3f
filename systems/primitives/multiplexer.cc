#include "tracepick/systems/primitives/multiplexer.h"

#include <string>
#include <utility>

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {

Multiplexer::Multiplexer(std::vector<int> input_sizes) : input_sizes_(std::move(input_sizes)) {
  if (input_sizes_.empty()) internal::ThrowBadArgument("Multiplexer", "the list of input sizes is empty");
  for (size_t i = 0; i < input_sizes_.size(); ++i) {
    if (input_sizes_[i] < 1) {
      internal::ThrowBadArgument("Multiplexer", "input size " + std::to_string(i) + " must be >= 1, got " +
                                                    std::to_string(input_sizes_[i]));
    }
    output_size_ += input_sizes_[i];
  }
  for (size_t i = 0; i < input_sizes_.size(); ++i) DeclareVectorInputPort("u" + std::to_string(i), input_sizes_[i]);
  DeclareVectorOutputPort("y", output_size_, &Multiplexer::CalcY, {all_input_ports_ticket()});
}

void Multiplexer::CalcY(const Context& context, Eigen::VectorXd* y) const {
  Eigen::Index start = 0;
  for (int i = 0; i < num_input_ports(); ++i) {
    y->segment(start, input_sizes_[i]) = get_input_port(i).Eval(context);
    start += input_sizes_[i];
  }
}

}  // namespace tracepick::systems
