#include "tracepick/examples/servo/step_response_metrics.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::examples {
namespace {

struct Signal {
  std::vector<double> times, values;
};

template <typename F>
Signal Sample(F f, double dt, double t_end) {
  Signal s;
  for (int i = 0; i * dt <= t_end + 1e-12; ++i) {
    s.times.push_back(i * dt);
    s.values.push_back(f(i * dt));
  }
  return s;
}

// y = 1 − e^(−t/τ): rise time τ ln 9, settling (2 %) τ ln 50, no overshoot.
TEST(StepResponseMetricsTest, FirstOrderResponse) {
  const double tau = 0.2;
  const Signal s = Sample([&](double t) { return 1.0 - std::exp(-t / tau); }, 1e-3, 3.0);
  const StepResponseMetrics m = ComputeStepResponseMetrics(s.times, s.values, 1.0);
  EXPECT_DOUBLE_EQ(m.initial_value, 0.0);
  EXPECT_DOUBLE_EQ(m.target, 1.0);
  ASSERT_TRUE(m.rise_time_s.has_value());
  EXPECT_NEAR(*m.rise_time_s, tau * std::log(9.0), 1e-5);
  EXPECT_DOUBLE_EQ(m.overshoot_pct, 0.0);
  ASSERT_TRUE(m.settling_time_s.has_value());
  EXPECT_NEAR(*m.settling_time_s, tau * std::log(50.0), 1e-5);
  EXPECT_NEAR(m.steady_state_error, std::exp(-3.0 / tau), 1e-12);
}

// Underdamped second order: overshoot exp(−π ζ / sqrt(1 − ζ²)).
TEST(StepResponseMetricsTest, SecondOrderOvershoot) {
  const double zeta = 0.3, wn = 10.0, wd = wn * std::sqrt(1 - zeta * zeta);
  const auto y = [&](double t) {
    return 2.0 - 2.0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  const Signal s = Sample(y, 1e-4, 3.0);
  const StepResponseMetrics m = ComputeStepResponseMetrics(s.times, s.values, 2.0);
  EXPECT_NEAR(m.overshoot_pct, 100.0 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)), 1e-3);
  EXPECT_NEAR(m.peak_time_s, M_PI / wd, 1e-4);
  EXPECT_NEAR(m.peak_value, 2.0 * (1.0 + m.overshoot_pct / 100.0), 1e-9);
  ASSERT_TRUE(m.settling_time_s.has_value());
  EXPECT_LT(*m.settling_time_s, 4.5 / (zeta * wn));  // inside the envelope bound
  EXPECT_GT(*m.settling_time_s, 0.5);
}

TEST(StepResponseMetricsTest, ADownwardStepIsMeasuredTheSameWay) {
  const double tau = 0.1;
  const Signal s = Sample([&](double t) { return 3.0 - 2.0 * (1.0 - std::exp(-t / tau)); }, 1e-3, 2.0);
  const StepResponseMetrics m = ComputeStepResponseMetrics(s.times, s.values, 1.0);
  EXPECT_NEAR(*m.rise_time_s, tau * std::log(9.0), 1e-5);
  EXPECT_NEAR(*m.settling_time_s, tau * std::log(50.0), 1e-5);
  EXPECT_DOUBLE_EQ(m.overshoot_pct, 0.0);
  EXPECT_NEAR(m.steady_state_error, 1.0 - (1.0 + 2.0 * std::exp(-20.0)), 1e-12);
}

TEST(StepResponseMetricsTest, ReportsWhatWasNotReached) {
  // Reaches only half the step: no rise time, never settles.
  const Signal slow = Sample([](double t) { return 0.5 * t; }, 0.01, 1.0);
  const StepResponseMetrics m = ComputeStepResponseMetrics(slow.times, slow.values, 1.0);
  EXPECT_FALSE(m.rise_time_s.has_value());
  EXPECT_FALSE(m.settling_time_s.has_value());
  EXPECT_DOUBLE_EQ(m.steady_state_error, 0.5);
  std::ostringstream table;
  PrintStepResponseTable(table, m);
  EXPECT_NE(table.str().find("settling time (2%)   not reached"), std::string::npos) << table.str();
  // Already at the target after the first sample: settled at once.
  const StepResponseMetrics jump = ComputeStepResponseMetrics({0.0, 1.0, 2.0}, {0.0, 1.0, 1.0}, 1.0);
  EXPECT_DOUBLE_EQ(*jump.settling_time_s, 1.0 - 0.02);  // crosses into the band just before 1 s
}

TEST(StepResponseMetricsTest, ReadsALogUsingTheLastSetpoint) {
  systems::VectorLog log(2);
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 1e-3;
    log.Append(t, Eigen::Vector2d(0.5, 0.5 * (1.0 - std::exp(-t / 0.1))));
  }
  const StepResponseMetrics m = ComputeStepResponseMetrics(log, 0, 1);
  EXPECT_DOUBLE_EQ(m.target, 0.5);
  EXPECT_NEAR(*m.settling_time_s, 0.1 * std::log(50.0), 1e-5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeStepResponseMetrics(log, 0, 2), std::logic_error, "row 2 is out of range");
}

TEST(StepResponseMetricsTest, RejectsBadInput) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeStepResponseMetrics({0.0, 1.0}, {0.0}, 1.0), std::logic_error,
                                  "got 2 times but 1 values");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeStepResponseMetrics(std::vector<double>{0.0}, std::vector<double>{0.0}, 1.0), std::logic_error, "at least 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeStepResponseMetrics({0.0, 0.0}, {0.0, 1.0}, 1.0), std::logic_error,
                                  "times must increase");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeStepResponseMetrics({0.0, 1.0}, {1.0, 1.0}, 1.0), std::logic_error,
                                  "there is no step");
}

}  // namespace
}  // namespace tracepick::examples
