#pragma once

#include <optional>
#include <ostream>
#include <vector>

#include "tracepick/systems/primitives/vector_log.h"

namespace tracepick::examples {

/// How ComputeStepResponseMetrics measures a step response.
struct StepResponseOptions {
  /// Settling band, as a fraction of the step size (0.02 = the usual 2 % criterion).
  double settling_band{0.02};
  /// Rise time is measured between these fractions of the step (10 % → 90 %).
  double rise_low{0.1};
  double rise_high{0.9};
};

/// The classic figures of a step response from `initial_value` (the first sample) to
/// `target`. Times are seconds from the first sample (the step). Crossing times are linearly
/// interpolated between samples, so they do not snap to the sample grid.
struct StepResponseMetrics {
  double initial_value{0.0};
  double target{0.0};
  /// The band used for settling_time_s (a fraction of the step).
  double settling_band{0.02};
  /// Time from rise_low to rise_high of the step; empty if the response never reaches rise_high.
  std::optional<double> rise_time_s;
  /// How far the response goes beyond the target, in % of the step (0 when it never does).
  double overshoot_pct{0.0};
  /// From the step until the response enters the settling band for good; empty if the last
  /// sample is still outside the band (not settled within the log).
  std::optional<double> settling_time_s;
  /// target − last sample (signed, same units as the signal).
  double steady_state_error{0.0};
  /// The extreme sample in the direction of the step, and when it happened.
  double peak_value{0.0};
  double peak_time_s{0.0};
};

/// Metrics of `values` sampled at `times` (same length >= 2, times increasing) for a step to
/// `target`. Throws std::logic_error for mismatched or too short inputs, non-increasing times,
/// a target equal to the first sample (no step) or invalid options.
StepResponseMetrics ComputeStepResponseMetrics(const std::vector<double>& times, const std::vector<double>& values,
                                               double target, const StepResponseOptions& options = {});

/// The same from a VectorLog: the response is row `output_row`, the target is row `target_row`
/// at the last sample (the setpoint the response should have reached).
StepResponseMetrics ComputeStepResponseMetrics(const systems::VectorLog& log, int target_row, int output_row,
                                               const StepResponseOptions& options = {});

/// A short human-readable table (one metric per line, each line starting with `indent`).
void PrintStepResponseTable(std::ostream& out, const StepResponseMetrics& metrics, const char* unit = "m",
                            const char* indent = "  ");

}  // namespace tracepick::examples
