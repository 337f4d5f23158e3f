#include "tracepick/examples/servo/mass_spring_damper_plant.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::examples {
namespace {

using systems::testing::OutputNear;
using systems::testing::PortHarness;
using systems::testing::VectorNear;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Underdamped free response of m x'' + c x' + k x = 0 from (x0, v0): [x(t), v(t)].
Eigen::Vector2d FreeResponse(const MassSpringDamperParameters& p, double x0, double v0, double t) {
  const double wn = std::sqrt(p.stiffness / p.mass);
  const double zeta = p.damping / (2.0 * std::sqrt(p.stiffness * p.mass));
  const double sigma = zeta * wn;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double decay = std::exp(-sigma * t);
  const double c = std::cos(wd * t), s = std::sin(wd * t);
  return {decay * (x0 * c + (v0 + sigma * x0) / wd * s), decay * (v0 * c - (sigma * v0 + wn * wn * x0) / wd * s)};
}

TEST(MassSpringDamperPlantTest, DeclaresItsPortsStateAndEvent) {
  MassSpringDamperPlant plant({2.0, 50.0, 1.5}, 0.01);
  ASSERT_EQ(plant.num_input_ports(), 1);
  EXPECT_EQ(plant.get_input_port(0).get_name(), "force");
  EXPECT_EQ(plant.get_input_port(0).size(), 1);
  ASSERT_EQ(plant.num_output_ports(), 2);
  EXPECT_EQ(plant.GetOutputPort("position").size(), 1);
  EXPECT_EQ(plant.GetOutputPort("velocity").size(), 1);
  ASSERT_EQ(plant.events().size(), 1u);
  EXPECT_EQ(plant.events()[0].kind, systems::EventKind::kDiscreteUpdate);
  EXPECT_EQ(plant.events()[0].trigger, systems::TriggerType::kPeriodic);
  EXPECT_DOUBLE_EQ(plant.events()[0].period, 0.01);
  EXPECT_EQ(plant.num_numeric_parameters(), 1);
}

// The exact ZOH discretization reproduces the continuous solution at every sample time.
TEST(MassSpringDamperPlantTest, FreeResponseMatchesTheAnalyticSolution) {
  const MassSpringDamperParameters p{2.0, 50.0, 1.5};  // zeta = 0.075: underdamped
  const double h = 0.01, x0 = 0.3, v0 = -0.7;
  MassSpringDamperPlant plant(p, h, Eigen::Vector2d(x0, v0));
  PortHarness harness(plant);
  harness.Fix("force", 0.0);
  EXPECT_TRUE(OutputNear(harness, "position", Eigen::VectorXd::Constant(1, x0)));
  EXPECT_TRUE(OutputNear(harness, "velocity", Eigen::VectorXd::Constant(1, v0)));
  for (int k = 1; k <= 500; ++k) {
    ASSERT_TRUE(harness.DiscreteUpdate().succeeded());
    const Eigen::Vector2d expected = FreeResponse(p, x0, v0, k * h);
    ASSERT_TRUE(OutputNear(harness, "position", expected.head<1>(), 1e-9)) << "at sample " << k;
    ASSERT_TRUE(OutputNear(harness, "velocity", expected.tail<1>(), 1e-9)) << "at sample " << k;
  }
}

// A constant force F is the same as the free response around the static deflection F / k.
TEST(MassSpringDamperPlantTest, ConstantForceSettlesAtTheStaticDeflection) {
  const MassSpringDamperParameters p{2.0, 50.0, 4.0};
  const double h = 0.01, force = 3.0;
  MassSpringDamperPlant plant(p, h);
  PortHarness harness(plant);
  harness.Fix("force", force);
  for (int k = 1; k <= 200; ++k) {
    harness.DiscreteUpdate();
    const Eigen::Vector2d expected = Eigen::Vector2d(force / p.stiffness, 0.0) +
                                     FreeResponse(p, -force / p.stiffness, 0.0, k * h);
    ASSERT_TRUE(VectorNear(harness.context().get_discrete_state(), expected, 1e-9)) << "at sample " << k;
  }
  for (int k = 0; k < 3000; ++k) harness.DiscreteUpdate();  // 32 s in all: e^(-1 * 32) is negligible
  EXPECT_TRUE(OutputNear(harness, "position", Eigen::VectorXd::Constant(1, force / p.stiffness), 1e-12));
  EXPECT_TRUE(OutputNear(harness, "velocity", Eigen::VectorXd::Zero(1), 1e-12));
}

TEST(MassSpringDamperPlantTest, DiscretizesAFreeMassExactly) {
  // m x'' = F: Ad = [[1, h], [0, 1]], Bd = [h^2 / 2m, h / m].
  const double h = 0.1, m = 4.0;
  const MassSpringDamperDiscretization d = MassSpringDamperPlant::Discretize({m, 0.0, 0.0}, h);
  EXPECT_TRUE(VectorNear(Eigen::Map<const Eigen::VectorXd>(d.Ad.data(), 4), Eigen::Vector4d(1, 0, h, 1), 1e-15));
  EXPECT_TRUE(VectorNear(d.Bd, Eigen::Vector2d(h * h / (2 * m), h / m), 1e-15));
}

TEST(MassSpringDamperPlantTest, OutputsDoNotDependOnTheForce) {
  MassSpringDamperPlant plant({1.0, 10.0, 1.0}, 0.01, Eigen::Vector2d(0.5, 0.25));
  EXPECT_TRUE(plant.GetDirectFeedthroughs().empty());
  EXPECT_FALSE(plant.HasDirectFeedthrough(0, 0));
  EXPECT_FALSE(plant.HasDirectFeedthrough(0, 1));
  PortHarness harness(plant);
  harness.Fix("force", 1.0);
  EXPECT_TRUE(OutputNear(harness, "position", Eigen::VectorXd::Constant(1, 0.5)));
  harness.Fix("force", 100.0);  // a new force changes nothing until the next update
  EXPECT_TRUE(OutputNear(harness, "position", Eigen::VectorXd::Constant(1, 0.5)));
  EXPECT_TRUE(OutputNear(harness, "velocity", Eigen::VectorXd::Constant(1, 0.25)));
}

TEST(MassSpringDamperPlantTest, StateAndParametersAreSettableInTheContext) {
  MassSpringDamperPlant plant({1.0, 0.0, 0.0}, 0.5);
  PortHarness harness(plant);
  plant.SetPositionAndVelocity(&harness.context(), 1.0, 2.0);
  EXPECT_TRUE(OutputNear(harness, "velocity", Eigen::VectorXd::Constant(1, 2.0)));
  plant.SetParameters(&harness.context(), {2.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(plant.GetParameters(harness.context()).mass, 2.0);
  // The cached discretization follows the new mass: a 1 N push for 0.5 s on 2 kg.
  harness.Fix("force", 1.0);
  harness.DiscreteUpdate();
  EXPECT_TRUE(OutputNear(harness, "position", Eigen::VectorXd::Constant(1, 1.0 + 2.0 * 0.5 + 0.5 * 0.25 / 2.0), 1e-14));
  EXPECT_TRUE(OutputNear(harness, "velocity", Eigen::VectorXd::Constant(1, 2.0 + 0.25), 1e-14));
  TRACEPICK_EXPECT_THROWS_MESSAGE(plant.SetParameters(&harness.context(), {-1.0, 0.0, 0.0}), std::logic_error,
                                  "MassSpringDamperPlant: mass must be positive and finite, got -1");
}

TEST(MassSpringDamperPlantTest, RandomParametersStayWithinTheUncertainty) {
  const MassSpringDamperParameters nominal{1.0, 20.0, 2.0};
  MassSpringDamperPlant plant(nominal, 0.01, Eigen::Vector2d::Zero(), 0.2);
  auto context = plant.CreateDefaultContext();
  EXPECT_DOUBLE_EQ(plant.GetParameters(*context).stiffness, 20.0);
  double previous_mass = 0.0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    RandomGenerator generator(seed);
    plant.SetRandomContext(context.get(), &generator);
    const MassSpringDamperParameters p = plant.GetParameters(*context);
    EXPECT_GE(p.mass, 0.8);
    EXPECT_LE(p.mass, 1.2);
    EXPECT_GE(p.stiffness, 16.0);
    EXPECT_LE(p.stiffness, 24.0);
    EXPECT_GE(p.damping, 1.6);
    EXPECT_LE(p.damping, 2.4);
    EXPECT_NE(p.mass, previous_mass);
    previous_mass = p.mass;
    // The cached discretization is the one of the drawn parameters.
    const MassSpringDamperDiscretization expected = MassSpringDamperPlant::Discretize(p, 0.01);
    EXPECT_EQ(plant.GetDiscretization(*context).Ad, expected.Ad);
  }
  // Same seed, same draw; no uncertainty, no change.
  RandomGenerator a(7), b(7);
  auto other = plant.CreateDefaultContext();
  plant.SetRandomContext(context.get(), &a);
  plant.SetRandomContext(other.get(), &b);
  EXPECT_EQ(plant.GetParameters(*context).damping, plant.GetParameters(*other).damping);
  MassSpringDamperPlant certain(nominal, 0.01);
  auto certain_context = certain.CreateDefaultContext();
  certain.SetRandomContext(certain_context.get(), &a);
  EXPECT_EQ(certain.GetParameters(*certain_context).mass, 1.0);
}

TEST(MassSpringDamperPlantTest, RejectsBadArguments) {
  using P = MassSpringDamperParameters;
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant({0.0, 1.0, 1.0}, 0.1), std::logic_error,
                                  "MassSpringDamperPlant: mass must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant(P{kNaN, 1.0, 1.0}, 0.1), std::logic_error, "mass");
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant(P{1.0, -2.0, 1.0}, 0.1), std::logic_error,
                                  "stiffness must be finite and >= 0, got -2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant(P{1.0, 1.0, -0.5}, 0.1), std::logic_error,
                                  "damping must be finite and >= 0, got -0.5");
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant(P{}, 0.0), std::logic_error,
                                  "period must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant(P{}, kInf), std::logic_error, "period");
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant(P{}, 0.1, Eigen::Vector2d(kNaN, 0)), std::logic_error,
                                  "initial state must be finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(MassSpringDamperPlant(P{}, 0.1, Eigen::Vector2d::Zero(), 1.0), std::logic_error,
                                  "relative uncertainty must be in [0, 1), got 1");
}

}  // namespace
}  // namespace tracepick::examples
