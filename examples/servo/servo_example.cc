// The servo example: builds the diagram, prints its Graphviz text, simulates a step and prints
// the step-response figures. Usage: servo_example [CONFIG.yaml]
//
// Render the graph with:  servo_example | sed -n '/^digraph/,/^}/p' | dot -Tsvg -o servo.svg

#include <exception>
#include <iostream>
#include <string>

#include "tracepick/examples/servo/servo_config.h"
#include "tracepick/examples/servo/servo_diagram.h"
#include "tracepick/examples/servo/step_response_metrics.h"
#include "tracepick/systems/analysis/simulator.h"

int main(int argc, char** argv) {
  using namespace tracepick;
  using examples::ServoDiagram;
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << "usage: " << argv[0] << " [CONFIG.yaml]\n"
              << "Simulates the PID servo on the mass-spring-damper plant (examples/servo/servo.yaml documents the "
                 "config) and prints the step response.\n";
    return 0;
  }
  try {
    if (argc > 2) {
      std::cerr << "usage: " << argv[0] << " [CONFIG.yaml]\n";
      return 2;
    }
    const examples::ServoConfig config =
        argc == 2 ? examples::ServoConfig::FromYamlFile(argv[1]) : examples::ServoConfig{};
    const ServoDiagram servo = examples::BuildServoDiagram(config);
    std::cout << servo.diagram->GetGraphvizString() << "\n";

    systems::Simulator simulator(*servo.diagram);
    simulator.AdvanceTo(config.duration);
    const systems::VectorLog& log = servo.GetLog(simulator.get_context());
    const examples::StepResponseMetrics metrics =
        examples::ComputeStepResponseMetrics(log, ServoDiagram::kSetpointRow, ServoDiagram::kPositionRow);
    std::cout << "step response (" << log.num_samples() << " samples, " << simulator.get_num_steps_taken()
              << " steps):\n";
    examples::PrintStepResponseTable(std::cout, metrics);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "servo_example: error: " << e.what() << "\n";
    return 1;
  }
}
