#include "tracepick/systems/primitives/demultiplexer.h"

#include <string>
#include <utility>

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {

Demultiplexer::Demultiplexer(std::vector<int> output_sizes) : output_sizes_(std::move(output_sizes)) {
  if (output_sizes_.empty()) internal::ThrowBadArgument("Demultiplexer", "the list of output sizes is empty");
  for (size_t i = 0; i < output_sizes_.size(); ++i) {
    if (output_sizes_[i] < 1) {
      internal::ThrowBadArgument("Demultiplexer", "output size " + std::to_string(i) + " must be >= 1, got " +
                                                      std::to_string(output_sizes_[i]));
    }
    input_size_ += output_sizes_[i];
  }
  DeclareVectorInputPort("u", input_size_);
  Eigen::Index start = 0;
  for (size_t i = 0; i < output_sizes_.size(); ++i) {
    const int size = output_sizes_[i];
    DeclareVectorOutputPort(
        "y" + std::to_string(i), size,
        [this, start, size](const Context& context, Eigen::VectorXd* y) {
          *y = get_input_port(0).Eval(context).segment(start, size);
        },
        {input_port_ticket(0)});
    start += size;
  }
}

}  // namespace tracepick::systems
