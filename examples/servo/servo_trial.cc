#include "tracepick/examples/servo/servo_trial.h"

namespace tracepick::examples {

bool IsServoSuccess(const StepResponseMetrics& metrics, const ServoConfig& config) {
  return metrics.settling_time_s.has_value() && metrics.overshoot_pct < config.max_overshoot_pct;
}

std::function<ServoTrialRecord(const systems::TrialInfo&)> MakeServoTrial(const ServoDiagram& servo,
                                                                          const ServoConfig& config) {
  const ServoDiagram* handles = &servo;
  return systems::MakeSimulationTrial<ServoTrialRecord>(
      *servo.diagram, config.duration,
      [handles, config](const systems::Context& context, const systems::SimulatorStatus&) {
        ServoTrialRecord record;
        record.parameters = handles->GetPlantParameters(context);
        record.metrics = ComputeStepResponseMetrics(handles->GetLog(context), ServoDiagram::kSetpointRow,
                                                    ServoDiagram::kPositionRow);
        record.success = IsServoSuccess(record.metrics, config);
        return record;
      });
}

}  // namespace tracepick::examples
