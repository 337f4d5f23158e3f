#include "tracepick/examples/servo/servo_diagram.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/examples/servo/servo_trial.h"
#include "tracepick/systems/analysis/monte_carlo.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::examples {
namespace {

TEST(ServoDiagramTest, WiresTheLoopWithoutAnAlgebraicLoop) {
  const ServoDiagram servo = BuildServoDiagram(ServoConfig{});
  ASSERT_NE(servo.diagram, nullptr);
  EXPECT_EQ(servo.diagram->get_name(), "servo");
  EXPECT_EQ(servo.diagram->num_subsystems(), 5);
  for (const char* name : {"setpoint", "controller", "plant", "log_mux", "logger"}) {
    EXPECT_TRUE(servo.diagram->HasSubsystemNamed(name)) << name;
  }
  EXPECT_EQ(&servo.diagram->GetSubsystemByName("plant"), servo.plant);
  EXPECT_EQ(servo.logger->size(), ServoDiagram::kLogSize);
  EXPECT_EQ(ServoLogColumns().size(), static_cast<size_t>(ServoDiagram::kLogSize));
  const std::string dot = servo.diagram->GetGraphvizString();
  EXPECT_NE(dot.find("PidController"), std::string::npos);
  EXPECT_NE(dot.find("MassSpringDamperPlant"), std::string::npos);
}

TEST(ServoDiagramTest, SettlesAtTheSetpoint) {
  ServoConfig config;
  config.setpoint = 0.05;
  const ServoDiagram servo = BuildServoDiagram(config);
  systems::Simulator simulator(*servo.diagram);
  simulator.AdvanceTo(config.duration);
  const systems::VectorLog& log = servo.GetLog(simulator.get_context());
  const int expected_samples = static_cast<int>(std::lround(config.duration / config.period)) + 1;
  ASSERT_EQ(log.num_samples(), expected_samples);
  const Eigen::VectorXd last = log.sample(log.num_samples() - 1);
  EXPECT_DOUBLE_EQ(last[ServoDiagram::kSetpointRow], 0.05);
  EXPECT_NEAR(last[ServoDiagram::kPositionRow], 0.05, 1e-4);
  EXPECT_NEAR(last[ServoDiagram::kVelocityRow], 0.0, 1e-3);
  // Holding x = 0.05 against the spring takes k x = 1 N.
  EXPECT_NEAR(last[ServoDiagram::kCommandRow], config.plant.stiffness * 0.05, 0.02);
  // The command never leaves the saturation limits.
  for (int i = 0; i < log.num_samples(); ++i) {
    ASSERT_LE(std::abs(log.sample(i)[ServoDiagram::kCommandRow]), config.u_max);
  }
  // The first sample is the initial state and the command before any controller update.
  EXPECT_EQ(log.sample(0)[ServoDiagram::kPositionRow], 0.0);
  EXPECT_EQ(log.sample(0)[ServoDiagram::kCommandRow], 0.0);

  const StepResponseMetrics m =
      ComputeStepResponseMetrics(log, ServoDiagram::kSetpointRow, ServoDiagram::kPositionRow);
  ASSERT_TRUE(m.settling_time_s.has_value());
  EXPECT_LT(*m.settling_time_s, config.duration);
  EXPECT_LT(m.overshoot_pct, config.max_overshoot_pct);
  EXPECT_TRUE(IsServoSuccess(m, config));
}

TEST(ServoDiagramTest, RejectsAnInvalidConfigNamingTheKey) {
  ServoConfig config;
  config.plant.mass = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildServoDiagram(config), std::runtime_error, "key 'plant.mass'");
}

TEST(ServoTrialTest, MonteCarloResultsDoNotDependOnTheThreadCount) {
  ServoConfig config;
  config.duration = 0.6;
  const ServoDiagram servo = BuildServoDiagram(config);
  const auto trial = MakeServoTrial(servo, config);
  const auto one = systems::RunMonteCarlo<ServoTrialRecord>({12, 42, 1}, trial);
  const auto two = systems::RunMonteCarlo<ServoTrialRecord>({12, 42, 2}, trial);
  ASSERT_EQ(one.size(), 12u);
  ASSERT_EQ(two.size(), 12u);
  for (size_t i = 0; i < one.size(); ++i) {
    ASSERT_TRUE(one[i].ok()) << one[i].error;
    ASSERT_TRUE(two[i].ok()) << two[i].error;
    const ServoTrialRecord& a = *one[i].record;
    const ServoTrialRecord& b = *two[i].record;
    EXPECT_EQ(one[i].seed, two[i].seed);
    EXPECT_EQ(a.parameters.mass, b.parameters.mass);
    EXPECT_EQ(a.parameters.stiffness, b.parameters.stiffness);
    EXPECT_EQ(a.parameters.damping, b.parameters.damping);
    EXPECT_EQ(a.metrics.overshoot_pct, b.metrics.overshoot_pct);
    EXPECT_EQ(a.metrics.settling_time_s, b.metrics.settling_time_s);
    EXPECT_EQ(a.metrics.steady_state_error, b.metrics.steady_state_error);
    EXPECT_EQ(a.success, b.success);
    // Randomized within ±20 %.
    EXPECT_NEAR(a.parameters.mass, config.plant.mass, 0.2 * config.plant.mass + 1e-12);
    EXPECT_NEAR(a.parameters.damping, config.plant.damping, 0.2 * config.plant.damping + 1e-12);
  }
  EXPECT_NE(one[0].record->parameters.mass, one[1].record->parameters.mass);
  // A trial replays alone.
  const auto replay = systems::RunTrial<ServoTrialRecord>(42, 5, trial);
  EXPECT_EQ(replay.record->metrics.overshoot_pct, one[5].record->metrics.overshoot_pct);
}

}  // namespace
}  // namespace tracepick::examples
