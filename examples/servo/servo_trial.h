#pragma once

#include <functional>

#include "tracepick/examples/servo/servo_diagram.h"
#include "tracepick/examples/servo/step_response_metrics.h"
#include "tracepick/systems/analysis/monte_carlo.h"

namespace tracepick::examples {

/// What one Monte-Carlo trial of the servo measured.
struct ServoTrialRecord {
  MassSpringDamperParameters parameters;  ///< the randomized plant of this trial
  StepResponseMetrics metrics;
  /// Settled (2 % band) within the simulated duration with overshoot below max_overshoot_pct.
  bool success{false};
};

/// The success criterion of the servo evaluation (see ServoTrialRecord::success).
bool IsServoSuccess(const StepResponseMetrics& metrics, const ServoConfig& config);

/// A trial function for systems::RunMonteCarlo: simulates `servo` (which must outlive the
/// function) for config.duration in a context randomized from the trial's seed — the plant
/// draws its parameters from it — and measures the step response. A pure function of the seed,
/// so the results do not depend on the thread count.
std::function<ServoTrialRecord(const systems::TrialInfo&)> MakeServoTrial(const ServoDiagram& servo,
                                                                          const ServoConfig& config);

}  // namespace tracepick::examples
