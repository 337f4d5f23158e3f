#include "tracepick/examples/servo/step_response_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tracepick::examples {
namespace {

[[noreturn]] void ThrowBad(const std::string& problem) {
  throw std::logic_error("ComputeStepResponseMetrics: " + problem);
}

// Time at which the straight line through (t0, a0) and (t1, a1) reaches `level`.
double Crossing(double t0, double a0, double t1, double a1, double level) {
  if (a1 == a0) return t1;
  return t0 + (t1 - t0) * (level - a0) / (a1 - a0);
}

std::string Seconds(const std::optional<double>& t) {
  if (!t) return "not reached";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f s", *t);
  return buffer;
}

}  // namespace

StepResponseMetrics ComputeStepResponseMetrics(const std::vector<double>& times, const std::vector<double>& values,
                                               double target, const StepResponseOptions& options) {
  if (times.size() != values.size()) {
    ThrowBad("got " + std::to_string(times.size()) + " times but " + std::to_string(values.size()) + " values");
  }
  if (times.size() < 2) ThrowBad("need at least 2 samples, got " + std::to_string(times.size()));
  for (size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) ThrowBad("times must increase; sample " + std::to_string(i) + " does not");
  }
  if (!(options.settling_band > 0.0) || !(options.rise_low >= 0.0 && options.rise_low < options.rise_high &&
                                          options.rise_high <= 1.0)) {
    ThrowBad("options must have settling_band > 0 and 0 <= rise_low < rise_high <= 1");
  }
  StepResponseMetrics m;
  m.initial_value = values.front();
  m.target = target;
  m.settling_band = options.settling_band;
  const double step = target - m.initial_value;
  if (!std::isfinite(step) || step == 0.0) ThrowBad("the target equals the first sample: there is no step");

  const size_t n = values.size();
  const double t0 = times.front();
  // Normalized response: 0 at the start, 1 at the target, whatever the step's sign.
  std::vector<double> s(n);
  for (size_t i = 0; i < n; ++i) s[i] = (values[i] - m.initial_value) / step;

  size_t peak = 0;
  for (size_t i = 1; i < n; ++i) {
    if (s[i] > s[peak]) peak = i;
  }
  m.peak_value = values[peak];
  m.peak_time_s = times[peak] - t0;
  m.overshoot_pct = std::max(0.0, (s[peak] - 1.0) * 100.0);

  // First crossings of rise_low and rise_high.
  std::optional<double> t_low, t_high;
  for (size_t i = 0; i < n && !t_high; ++i) {
    if (!t_low && s[i] >= options.rise_low) {
      t_low = i == 0 ? times[0] : Crossing(times[i - 1], s[i - 1], times[i], s[i], options.rise_low);
    }
    if (s[i] >= options.rise_high) {
      t_high = i == 0 ? times[0] : Crossing(times[i - 1], s[i - 1], times[i], s[i], options.rise_high);
    }
  }
  if (t_low && t_high) m.rise_time_s = *t_high - *t_low;

  // Settling: the last sample outside the band; the response settles where it crosses back in.
  const auto distance = [&](size_t i) { return std::abs(s[i] - 1.0); };
  const double band = options.settling_band;
  if (distance(n - 1) <= band) {
    size_t last_out = n;  // none
    for (size_t i = n; i-- > 0;) {
      if (distance(i) > band) {
        last_out = i;
        break;
      }
    }
    if (last_out == n) {
      m.settling_time_s = 0.0;
    } else {
      m.settling_time_s =
          Crossing(times[last_out], distance(last_out), times[last_out + 1], distance(last_out + 1), band) - t0;
    }
  }
  m.steady_state_error = target - values.back();
  return m;
}

StepResponseMetrics ComputeStepResponseMetrics(const systems::VectorLog& log, int target_row, int output_row,
                                               const StepResponseOptions& options) {
  for (int row : {target_row, output_row}) {
    if (row < 0 || row >= log.size()) {
      ThrowBad("row " + std::to_string(row) + " is out of range for a log of " + std::to_string(log.size()) +
               " values per sample");
    }
  }
  if (log.num_samples() < 2) ThrowBad("need at least 2 samples, got " + std::to_string(log.num_samples()));
  std::vector<double> values(static_cast<size_t>(log.num_samples()));
  for (int i = 0; i < log.num_samples(); ++i) values[static_cast<size_t>(i)] = log.sample(i)[output_row];
  return ComputeStepResponseMetrics(log.times(), values, log.sample(log.num_samples() - 1)[target_row], options);
}

void PrintStepResponseTable(std::ostream& out, const StepResponseMetrics& m, const char* unit, const char* indent) {
  char line[160];
  std::snprintf(line, sizeof(line), "%sstep                 %.6g -> %.6g %s\n", indent, m.initial_value, m.target, unit);
  out << line;
  out << indent << "rise time (10-90%)   " << Seconds(m.rise_time_s) << "\n";
  std::snprintf(line, sizeof(line), "%sovershoot            %.2f %%\n", indent, m.overshoot_pct);
  out << line;
  char label[32];
  std::snprintf(label, sizeof(label), "settling time (%g%%)", m.settling_band * 100.0);
  std::snprintf(line, sizeof(line), "%s%-21s", indent, label);
  out << line << Seconds(m.settling_time_s) << "\n";
  std::snprintf(line, sizeof(line), "%ssteady-state error   %.3g %s\n", indent, m.steady_state_error, unit);
  out << line;
}

}  // namespace tracepick::examples
