#include "tracepick/examples/servo/pid_controller.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::examples {
namespace {

using systems::testing::PortHarness;

constexpr double kInf = std::numeric_limits<double>::infinity();

double Command(PortHarness& h) { return h.EvalVector("command")[0]; }

TEST(PidControllerTest, DeclaresItsPortsAndEvent) {
  PidController pid({1.0, 0.0, 0.0, 0.0}, 0.01, 5.0);
  ASSERT_EQ(pid.num_input_ports(), 2);
  EXPECT_EQ(pid.get_input_port(0).get_name(), "setpoint");
  EXPECT_EQ(pid.get_input_port(1).get_name(), "measurement");
  ASSERT_EQ(pid.num_output_ports(), 1);
  EXPECT_EQ(pid.get_output_port(0).get_name(), "command");
  ASSERT_EQ(pid.events().size(), 1u);
  EXPECT_DOUBLE_EQ(pid.events()[0].period, 0.01);
}

// The command is computed in the update and held: no feedthrough, one sample of delay.
TEST(PidControllerTest, ProportionalOnlyCommandAppearsAfterTheUpdate) {
  PidController pid({2.0, 0.0, 0.0, 0.0}, 0.01, 10.0);
  EXPECT_TRUE(pid.GetDirectFeedthroughs().empty());
  PortHarness h(pid);
  h.Fix("setpoint", 1.0).Fix("measurement", 0.25);
  EXPECT_EQ(Command(h), 0.0);
  ASSERT_TRUE(h.DiscreteUpdate().succeeded());
  EXPECT_DOUBLE_EQ(Command(h), 1.5);
  h.Fix("measurement", 1.25);
  EXPECT_DOUBLE_EQ(Command(h), 1.5);  // the input alone changes nothing
  h.DiscreteUpdate();
  EXPECT_DOUBLE_EQ(Command(h), -0.5);
}

TEST(PidControllerTest, SaturatesTheCommand) {
  PidController pid({100.0, 0.0, 0.0, 0.0}, 0.01, 5.0);
  PortHarness h(pid);
  h.Fix("setpoint", 1.0).Fix("measurement", 0.0);
  h.DiscreteUpdate();
  EXPECT_EQ(Command(h), 5.0);
  h.Fix("setpoint", -1.0);
  h.DiscreteUpdate();
  EXPECT_EQ(Command(h), -5.0);
  h.Fix("setpoint", 0.01);
  h.DiscreteUpdate();
  EXPECT_DOUBLE_EQ(Command(h), 1.0);
}

TEST(PidControllerTest, IntegratesTheError) {
  const double h_s = 0.01;
  PidController pid({0.0, 4.0, 0.0, 0.0}, h_s, kInf);
  PortHarness h(pid);
  h.Fix("setpoint", 0.5).Fix("measurement", 0.0);
  for (int k = 1; k <= 10; ++k) {
    h.DiscreteUpdate();
    EXPECT_NEAR(pid.GetIntegral(h.context()), 0.5 * h_s * k, 1e-15);
    EXPECT_NEAR(Command(h), 4.0 * 0.5 * h_s * k, 1e-14);
  }
}

// Saturated for a long time, the integral stops growing; when the error reverses, the command
// leaves the limit at once instead of unwinding a huge integral.
TEST(PidControllerTest, AntiWindupKeepsTheIntegralBounded) {
  const double h_s = 0.01, kp = 0.01, ki = 10.0, u_max = 1.0;
  PidController pid({kp, ki, 0.0, 0.0}, h_s, u_max);
  PortHarness h(pid);
  h.Fix("setpoint", 10.0).Fix("measurement", 0.0);  // kp * e = 0.1: the integral drives it to the limit
  for (int k = 0; k < 1000; ++k) h.DiscreteUpdate();  // 10 s saturated
  EXPECT_EQ(Command(h), u_max);
  // Without anti-windup the integral would be 10 * 10 s = 100; it stops near (u_max − kp e) / ki.
  const double bound = (u_max - kp * 10.0) / ki + 10.0 * h_s;
  EXPECT_LE(pid.GetIntegral(h.context()), bound);
  EXPECT_GE(pid.GetIntegral(h.context()), 0.0);
  h.Fix("measurement", 10.5);  // overshoot: the error changes sign
  h.DiscreteUpdate();
  EXPECT_LT(Command(h), u_max);
  EXPECT_GT(Command(h), -u_max);
}

TEST(PidControllerTest, DerivativeIgnoresSetpointStepsAndActsOnTheMeasurement) {
  const double h_s = 0.01, kd = 2.0;
  PidController pid({0.0, 0.0, kd, 0.0}, h_s, kInf);
  PortHarness h(pid);
  h.Fix("setpoint", 0.0).Fix("measurement", 0.5);
  h.DiscreteUpdate();  // primes the previous measurement: no kick from the initial state
  EXPECT_EQ(Command(h), 0.0);
  h.Fix("setpoint", 10.0);  // a setpoint step
  h.DiscreteUpdate();
  EXPECT_EQ(Command(h), 0.0);
  h.Fix("measurement", 0.51);  // the measurement moves up at 1 m/s
  h.DiscreteUpdate();
  EXPECT_NEAR(Command(h), -kd * 0.01 / h_s, 1e-12);
}

// A measurement step through the filter: D[k] = a D[k−1] with a = Tf / (Tf + h) afterwards.
TEST(PidControllerTest, FiltersTheDerivative) {
  const double h_s = 0.01, kd = 1.0, tf = 0.04;
  PidController pid({0.0, 0.0, kd, tf}, h_s, kInf);
  PortHarness h(pid);
  h.Fix("setpoint", 0.0).Fix("measurement", 0.0);
  h.DiscreteUpdate();
  h.Fix("measurement", 0.1);
  h.DiscreteUpdate();
  double expected = -kd * 0.1 / (tf + h_s);
  EXPECT_NEAR(Command(h), expected, 1e-12);
  for (int k = 0; k < 5; ++k) {
    h.DiscreteUpdate();
    expected *= tf / (tf + h_s);
    EXPECT_NEAR(Command(h), expected, 1e-12);
  }
}

TEST(PidControllerTest, RejectsBadArguments) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(PidController({-1.0, 0.0, 0.0, 0.0}, 0.01, 1.0), std::logic_error,
                                  "PidController: kp must be finite and >= 0, got -1");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PidController({0.0, kInf, 0.0, 0.0}, 0.01, 1.0), std::logic_error, "ki");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PidController({0.0, 0.0, -2.0, 0.0}, 0.01, 1.0), std::logic_error, "kd");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PidController({0.0, 0.0, 0.0, -1.0}, 0.01, 1.0), std::logic_error,
                                  "derivative filter time constant");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PidController({}, 0.0, 1.0), std::logic_error,
                                  "PidController: the period must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PidController({}, 0.01, 0.0), std::logic_error,
                                  "PidController: u_max must be positive");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PidController({}, 0.01, std::nan("")), std::logic_error, "u_max");
}

}  // namespace
}  // namespace tracepick::examples
