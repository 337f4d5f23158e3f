#include "tracepick/examples/servo/servo_diagram.h"

#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/primitives/multiplexer.h"

namespace tracepick::examples {

using systems::ConstantVectorSource;
using systems::DiagramBuilder;
using systems::Multiplexer;
using systems::VectorLogger;

const systems::VectorLog& ServoDiagram::GetLog(const systems::Context& diagram_context) const {
  return logger->GetLog(diagram->GetSubsystemContext(*logger, diagram_context));
}

MassSpringDamperParameters ServoDiagram::GetPlantParameters(const systems::Context& diagram_context) const {
  return plant->GetParameters(diagram->GetSubsystemContext(*plant, diagram_context));
}

const std::vector<std::string>& ServoLogColumns() {
  static const std::vector<std::string> columns = {"setpoint", "position", "velocity", "command"};
  return columns;
}

ServoDiagram BuildServoDiagram(const ServoConfig& config) {
  config.Validate();
  ServoDiagram servo;
  DiagramBuilder builder("servo");
  servo.setpoint = builder.AddNamedSystem<ConstantVectorSource>("setpoint", Eigen::VectorXd::Constant(1, config.setpoint));
  servo.controller = builder.AddNamedSystem<PidController>("controller", config.gains, config.period, config.u_max);
  servo.plant = builder.AddNamedSystem<MassSpringDamperPlant>(
      "plant", config.plant, config.period, Eigen::Vector2d(config.initial_position, config.initial_velocity),
      config.parameter_uncertainty);
  auto* mux = builder.AddNamedSystem<Multiplexer>("log_mux", std::vector<int>(ServoDiagram::kLogSize, 1));
  servo.logger = builder.AddNamedSystem<VectorLogger>("logger", ServoDiagram::kLogSize, config.period);

  const PidController& controller = *servo.controller;
  const MassSpringDamperPlant& plant = *servo.plant;
  builder.Connect(servo.setpoint->get_output_port(0), controller.GetInputPort("setpoint"));
  builder.Connect(plant.GetOutputPort("position"), controller.GetInputPort("measurement"));
  builder.Connect(controller.GetOutputPort("command"), plant.GetInputPort("force"));

  builder.Connect(servo.setpoint->get_output_port(0), mux->get_input_port(ServoDiagram::kSetpointRow));
  builder.Connect(plant.GetOutputPort("position"), mux->get_input_port(ServoDiagram::kPositionRow));
  builder.Connect(plant.GetOutputPort("velocity"), mux->get_input_port(ServoDiagram::kVelocityRow));
  builder.Connect(controller.GetOutputPort("command"), mux->get_input_port(ServoDiagram::kCommandRow));
  builder.Connect(*mux, *servo.logger);

  servo.diagram = builder.Build();
  return servo;
}

}  // namespace tracepick::examples
