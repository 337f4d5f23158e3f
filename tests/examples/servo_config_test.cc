#include "tracepick/examples/servo/servo_config.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::examples {
namespace {

void ExpectSame(const ServoConfig& a, const ServoConfig& b) {
  EXPECT_EQ(a.plant.mass, b.plant.mass);
  EXPECT_EQ(a.plant.stiffness, b.plant.stiffness);
  EXPECT_EQ(a.plant.damping, b.plant.damping);
  EXPECT_EQ(a.initial_position, b.initial_position);
  EXPECT_EQ(a.initial_velocity, b.initial_velocity);
  EXPECT_EQ(a.gains.kp, b.gains.kp);
  EXPECT_EQ(a.gains.ki, b.gains.ki);
  EXPECT_EQ(a.gains.kd, b.gains.kd);
  EXPECT_EQ(a.gains.derivative_filter_s, b.gains.derivative_filter_s);
  EXPECT_EQ(a.u_max, b.u_max);
  EXPECT_EQ(a.period, b.period);
  EXPECT_EQ(a.setpoint, b.setpoint);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.parameter_uncertainty, b.parameter_uncertainty);
  EXPECT_EQ(a.max_overshoot_pct, b.max_overshoot_pct);
}

TEST(ServoConfigTest, DefaultsAreValidAndAnEmptyDocumentKeepsThem) {
  EXPECT_NO_THROW(ServoConfig{}.Validate());
  ExpectSame(ServoConfig::FromYaml(""), ServoConfig{});
  ExpectSame(ServoConfig::FromYaml("plant:\ncontroller: {}\n"), ServoConfig{});
}

// The documented example file states the defaults.
TEST(ServoConfigTest, TheExampleFileHoldsTheDefaults) {
  ExpectSame(ServoConfig::FromYamlFile(TRACEPICK_SERVO_YAML), ServoConfig{});
}

TEST(ServoConfigTest, ParsesEveryKey) {
  const ServoConfig c = ServoConfig::FromYaml(R"(
plant: {mass: 2, stiffness: 30.5, damping: 0.25, initial_position: -0.1, initial_velocity: 0.5}
controller:
  kp: 10
  ki: 1e2
  kd: 0.5
  derivative_filter: 0.01
  u_max: .inf
period: 0.002
setpoint: 0.3
duration: 4
monte_carlo: {parameter_uncertainty: 0.1, max_overshoot_pct: 5}
)");
  EXPECT_EQ(c.plant.mass, 2.0);
  EXPECT_EQ(c.plant.stiffness, 30.5);
  EXPECT_EQ(c.plant.damping, 0.25);
  EXPECT_EQ(c.initial_position, -0.1);
  EXPECT_EQ(c.initial_velocity, 0.5);
  EXPECT_EQ(c.gains.kp, 10.0);
  EXPECT_EQ(c.gains.ki, 100.0);
  EXPECT_EQ(c.gains.kd, 0.5);
  EXPECT_EQ(c.gains.derivative_filter_s, 0.01);
  EXPECT_TRUE(std::isinf(c.u_max));
  EXPECT_EQ(c.period, 0.002);
  EXPECT_EQ(c.setpoint, 0.3);
  EXPECT_EQ(c.duration, 4.0);
  EXPECT_EQ(c.parameter_uncertainty, 0.1);
  EXPECT_EQ(c.max_overshoot_pct, 5.0);
}

TEST(ServoConfigTest, AnUnknownKeyIsNamedWithItsLine) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("period: 0.01\nplant:\n  masss: 2\n", "servo.yaml"),
                                  std::runtime_error, "servo.yaml:3: unknown key 'plant.masss' (known keys in 'plant': mass,");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("gain: 2\n", "a.yaml"), std::runtime_error,
                                  "a.yaml:1: unknown key 'gain'");
}

TEST(ServoConfigTest, AWrongTypeIsNamed) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("plant:\n  mass: heavy\n", "s.yaml"), std::runtime_error,
                                  "s.yaml:2: key 'plant.mass': expected a number, got 'heavy'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("plant: {mass: [1, 2]}", "s.yaml"), std::runtime_error,
                                  "key 'plant.mass': expected a number, got a list");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("period: '0.01'", "s.yaml"), std::runtime_error,
                                  "key 'period': expected a number, got the string \"0.01\"");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("setpoint:", "s.yaml"), std::runtime_error,
                                  "key 'setpoint': expected a number, got nothing");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("controller: 3", "s.yaml"), std::runtime_error,
                                  "key 'controller': expected a map of settings, got '3'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("- 1\n- 2\n", "s.yaml"), std::runtime_error,
                                  "s.yaml:1: expected a map of settings at the top level, got a list");
}

TEST(ServoConfigTest, AnOutOfRangeValueIsNamed) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("plant:\n  mass: -1\n", "s.yaml"), std::runtime_error,
                                  "s.yaml:2: key 'plant.mass': must be positive and finite, got -1");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("controller: {kd: -0.5}", "s.yaml"), std::runtime_error,
                                  "key 'controller.kd': must be finite and >= 0, got -0.5");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("period: .nan", "s.yaml"), std::runtime_error,
                                  "key 'period': must be positive and finite, got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("monte_carlo: {parameter_uncertainty: 1}", "s.yaml"),
                                  std::runtime_error, "key 'monte_carlo.parameter_uncertainty': must be in [0, 1)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("setpoint: 0", "s.yaml"), std::runtime_error,
                                  "s.yaml: setpoint: must differ from plant.initial_position");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYaml("period: 0.1\nduration: 0.05", "s.yaml"), std::runtime_error,
                                  "duration: must be at least one period");
}

TEST(ServoConfigTest, FileErrorsNameTheFile) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYamlFile("/nonexistent/servo.yaml"), std::runtime_error,
                                  "/nonexistent/servo.yaml: cannot open the config file");
  const std::string path = ::testing::TempDir() + "servo_config_test_bad.yaml";
  std::ofstream(path) << "plant:\n  mass: 1\n   stiffness: [\n";
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYamlFile(path), std::runtime_error, path + ":");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYamlFile(path), std::runtime_error, "invalid YAML");
  std::ofstream(path) << "plant:\n  damping: -3\n";
  TRACEPICK_EXPECT_THROWS_MESSAGE(ServoConfig::FromYamlFile(path), std::runtime_error,
                                  path + ":2: key 'plant.damping'");
  std::remove(path.c_str());
}

TEST(ServoConfigTest, ValidateNamesTheKeyOfAProgrammaticConfig) {
  ServoConfig c;
  c.plant.mass = -2.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(c.Validate(), std::runtime_error,
                                  "ServoConfig: key 'plant.mass': must be positive and finite, got -2");
  c = ServoConfig{};
  c.u_max = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(c.Validate(), std::runtime_error, "key 'controller.u_max'");
}

}  // namespace
}  // namespace tracepick::examples
