// Builds a two-block diagram with the installed tracepick headers and library:
//   diagram input "u" -> Doubler -> Doubler -> diagram output "y"
// and checks y == 4 u. Returns non-zero on a wrong value or an exception.
#include <cmath>
#include <exception>
#include <iostream>
#include <memory>

#include <Eigen/Core>

#include "tracepick/systems/framework/context.h"
#include "tracepick/systems/framework/diagram.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/input_port.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/framework/output_port.h"

namespace {

using tracepick::systems::Context;
using tracepick::systems::DiagramBuilder;
using tracepick::systems::LeafSystem;

// y = 2 u for a 1-vector.
class Doubler final : public LeafSystem {
 public:
  Doubler() : LeafSystem("doubler") {
    DeclareVectorInputPort("u", 1);
    DeclareVectorOutputPort("y", 1, &Doubler::CalcY);
  }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const { *y = 2.0 * get_input_port().Eval(context); }
};

}  // namespace

int main() {
  constexpr double kInput = 1.5;
  constexpr double kExpected = 4.0 * kInput;
  try {
    DiagramBuilder builder("consumer");
    auto* first = builder.AddNamedSystem<Doubler>("first");
    auto* second = builder.AddNamedSystem<Doubler>("second");
    builder.Connect(first->get_output_port(), second->get_input_port());
    builder.ExportInput(first->get_input_port(), "u");
    builder.ExportOutput(second->get_output_port(), "y");
    auto diagram = builder.Build();

    auto context = diagram->CreateDefaultContext();
    diagram->GetInputPort("u").FixValue(context.get(), kInput);
    const Eigen::VectorXd& y = diagram->GetOutputPort("y").Eval(*context);

    if (y.size() != 1 || std::abs(y[0] - kExpected) > 1e-12) {
      std::cerr << "consumer: FAILED: y = " << y.transpose() << ", expected " << kExpected << "\n";
      return 1;
    }
    std::cout << "consumer: OK: y = " << y[0] << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "consumer: FAILED with exception: " << e.what() << "\n";
    return 2;
  }
}
