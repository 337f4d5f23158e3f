#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tracepick/examples/servo/mass_spring_damper_plant.h"
#include "tracepick/examples/servo/pid_controller.h"
#include "tracepick/examples/servo/servo_config.h"
#include "tracepick/systems/framework/diagram.h"
#include "tracepick/systems/primitives/constant_vector_source.h"
#include "tracepick/systems/primitives/vector_logger.h"

namespace tracepick::examples {

/// The servo diagram and handles to the blocks a caller inspects. The pointers are owned by
/// `diagram` and live as long as it does.
struct ServoDiagram {
  /// Rows of the log recorded by `logger` (see ServoLogColumns()).
  enum LogRow : int { kSetpointRow = 0, kPositionRow = 1, kVelocityRow = 2, kCommandRow = 3, kLogSize = 4 };

  std::unique_ptr<systems::Diagram> diagram;
  const systems::ConstantVectorSource* setpoint{nullptr};
  const PidController* controller{nullptr};
  const MassSpringDamperPlant* plant{nullptr};
  const systems::VectorLogger* logger{nullptr};

  /// The log in `diagram_context` (a context of `diagram`).
  const systems::VectorLog& GetLog(const systems::Context& diagram_context) const;
  /// The plant parameters in `diagram_context` (randomized in a Monte-Carlo trial).
  MassSpringDamperParameters GetPlantParameters(const systems::Context& diagram_context) const;
};

/// {"setpoint", "position", "velocity", "command"}: the names of the log rows, for CSV headers.
const std::vector<std::string>& ServoLogColumns();

/// A position servo: a constant setpoint (a step at t = 0 from the plant's initial position)
/// feeds a PidController that drives a MassSpringDamperPlant; the plant's position is fed back
/// as the measurement. Both run at config.period. A VectorLogger records
/// [setpoint, position, velocity, command] every period (a Multiplexer stacks them).
///
///   setpoint ──► controller ──command──► plant ──position──┬──► mux ──► logger
///                    ▲                                     │
///                    └──────────── measurement ◄───────────┘
///
/// The loop needs no algebraic-loop solver because neither the controller nor the plant has
/// direct feedthrough. The plant randomizes ±config.parameter_uncertainty in SetRandomContext.
/// Throws std::runtime_error (naming the key) if the config is invalid.
ServoDiagram BuildServoDiagram(const ServoConfig& config);

}  // namespace tracepick::examples
