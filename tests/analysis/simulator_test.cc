#include "tracepick/systems/analysis/simulator.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/tests/framework/test_systems.h"

namespace tracepick::systems {
namespace {

using test::Accumulator;
using test::Constant;

// An accumulator fed by a constant 1 (period and offset configurable).
std::unique_ptr<Diagram> CountingDiagram(double period, double offset, const Accumulator** accumulator) {
  DiagramBuilder builder("counting");
  auto* one = builder.AddNamedSystem<Constant>("one", Eigen::VectorXd::Ones(1));
  auto* acc = builder.AddNamedSystem<Accumulator>("acc", 1, period, offset);
  builder.Connect(*one, *acc);
  builder.ExportOutput(acc->get_output_port(0), "count");
  *accumulator = acc;
  return builder.Build();
}

double Count(const Simulator& simulator) {
  return simulator.get_system().get_output_port(0).Eval(simulator.get_context())[0];
}

TEST(SimulatorTest, PeriodicUpdatesFollowTheDocumentedTiming) {
  const Accumulator* acc = nullptr;
  auto diagram = CountingDiagram(0.1, 0.0, &acc);
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.3);
  // Updates at 0, 0.1, 0.2; the one at 0.3 is pending until time moves on.
  EXPECT_EQ(Count(simulator), 3.0);
  EXPECT_EQ(simulator.get_context().get_time(), 0.3);
  EXPECT_EQ(simulator.get_num_steps_taken(), 3);
  EXPECT_EQ(simulator.get_num_discrete_updates(), 3);
  simulator.AdvanceTo(0.35);
  EXPECT_EQ(Count(simulator), 4.0);
  EXPECT_EQ(simulator.get_context().get_time(), 0.35);
  simulator.AdvanceTo(1.0);
  EXPECT_EQ(Count(simulator), 10.0);
}

TEST(SimulatorTest, OffsetsDelayTheFirstUpdate) {
  const Accumulator* acc = nullptr;
  auto diagram = CountingDiagram(0.1, 0.05, &acc);
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.3);
  EXPECT_EQ(Count(simulator), 3.0);  // 0.05, 0.15, 0.25
  EXPECT_EQ(simulator.get_num_steps_taken(), 4);  // to 0.05, 0.15, 0.25, 0.3
}

TEST(SimulatorTest, ManyPeriodsOverLongRunsDoNotDrift) {
  const Accumulator* acc = nullptr;
  auto diagram = CountingDiagram(0.001, 0.0, &acc);
  Simulator simulator(*diagram);
  simulator.AdvanceTo(10.0);
  EXPECT_EQ(Count(simulator), 10000.0);
  EXPECT_EQ(simulator.get_num_steps_taken(), 10000);
}

// Records every event it handles, in order (test instrumentation).
class Recorder final : public LeafSystem {
 public:
  explicit Recorder(std::vector<std::string>* log, double period = 0.5) : log_(log) {
    DeclareDiscreteState(1);
    DeclareInitializationUnrestrictedUpdateEvent(&Recorder::InitUnrestricted);
    DeclareInitializationDiscreteUpdateEvent(&Recorder::InitDiscrete);
    DeclareInitializationPublishEvent(&Recorder::InitPublish);
    DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, &Recorder::PeriodicUnrestricted);
    DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &Recorder::PeriodicDiscrete);
    DeclarePeriodicPublishEvent(period, 0.0, &Recorder::PeriodicPublish);
    DeclarePerStepPublishEvent(&Recorder::StepPublish);
  }

 private:
  void Note(const Context& c, const char* what) const { log_->push_back(std::string(what) + "@" + Time(c)); }
  static std::string Time(const Context& c) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", c.get_time());
    return buffer;
  }
  void InitUnrestricted(const Context& c, State*) const { Note(c, "init-unrestricted"); }
  void InitDiscrete(const Context& c, DiscreteValues*) const { Note(c, "init-discrete"); }
  void InitPublish(const Context& c) const { Note(c, "init-publish"); }
  void PeriodicUnrestricted(const Context& c, State*) const { Note(c, "unrestricted"); }
  void PeriodicDiscrete(const Context& c, DiscreteValues*) const { Note(c, "discrete"); }
  void PeriodicPublish(const Context& c) const { Note(c, "publish"); }
  void StepPublish(const Context& c) const { Note(c, "step-publish"); }
  std::vector<std::string>* log_;
};

TEST(SimulatorTest, EventsRunInTheDocumentedOrder) {
  std::vector<std::string> log;
  Recorder recorder(&log);
  Simulator simulator(recorder);
  simulator.AdvanceTo(0.5);
  const std::vector<std::string> expected = {
      "init-unrestricted@0", "init-discrete@0", "init-publish@0", "publish@0", "step-publish@0",
      "unrestricted@0",      "discrete@0",      "publish@0.5",    "step-publish@0.5"};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(simulator.get_num_publishes(), 3);  // dispatches: init, t0 (periodic + per-step), 0.5
  EXPECT_EQ(simulator.get_num_unrestricted_updates(), 2);
  EXPECT_EQ(simulator.get_num_discrete_updates(), 2);
  simulator.ResetStatistics();
  EXPECT_EQ(simulator.get_num_publishes(), 0);
  EXPECT_EQ(simulator.get_num_steps_taken(), 0);
}

TEST(SimulatorTest, PeriodsThatMeetAreHandledInOneStep) {
  std::vector<std::string> fast_log, slow_log;
  DiagramBuilder builder("two_rates");
  builder.AddNamedSystem<Recorder>("fast", &fast_log, 0.1);
  builder.AddNamedSystem<Recorder>("slow", &slow_log, 0.3);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.6);
  // Event times 0.1 .. 0.6; 0.3 and 0.6 are shared (3 * 0.1 is not exactly 0.3 in binary).
  EXPECT_EQ(simulator.get_num_steps_taken(), 6);
  EXPECT_EQ(std::count(slow_log.begin(), slow_log.end(), "publish@0.3"), 1);
  EXPECT_EQ(std::count(fast_log.begin(), fast_log.end(), "publish@0.3"), 1);
}

// x' = other's x: with simultaneous updates both read the pre-update values.
class Swapper final : public LeafSystem {
 public:
  explicit Swapper(double initial) {
    DeclareVectorInputPort("other", 1);
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, initial));
    DeclareStateOutputPort("x", 0);
    DeclarePeriodicDiscreteUpdateEvent(1.0, 0.0, &Swapper::Update);
  }

 private:
  void Update(const Context& c, DiscreteValues* next) const { next->get_mutable_value(0) = get_input_port(0).Eval(c); }
};

TEST(SimulatorTest, DiscreteUpdatesAreSimultaneous) {
  DiagramBuilder builder("swap");
  auto* a = builder.AddNamedSystem<Swapper>("a", 1.0);
  auto* b = builder.AddNamedSystem<Swapper>("b", 2.0);
  builder.Connect(*a, *b);
  builder.Connect(*b, *a);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const Context& context = simulator.get_context();
  EXPECT_EQ(a->get_output_port(0).Eval(diagram->GetSubsystemContext(*a, context))[0], 2.0);
  EXPECT_EQ(b->get_output_port(0).Eval(diagram->GetSubsystemContext(*b, context))[0], 1.0);
}

// Terminates (or fails) once its count reaches a limit.
class Limiter final : public LeafSystem {
 public:
  Limiter(double limit, bool fail) : limit_(limit), fail_(fail) {
    DeclareDiscreteState(1);
    DeclareStateOutputPort("x", 0);
    DeclarePeriodicDiscreteUpdateEvent(0.1, 0.0, &Limiter::Update);
  }

 private:
  EventStatus Update(const Context& c, DiscreteValues* next) const {
    next->get_mutable_value(0)[0] += 1;
    if (c.get_discrete_state(0)[0] + 1 >= limit_) {
      return fail_ ? EventStatus::Failed("vacuum lost") : EventStatus::ReachedTermination("part placed");
    }
    return EventStatus::Succeeded();
  }
  double limit_;
  bool fail_;
};

TEST(SimulatorTest, AHandlerCanEndTheRunEarly) {
  Limiter limiter(3, false);
  Simulator simulator(limiter);
  const SimulatorStatus status = simulator.AdvanceTo(10.0);
  EXPECT_TRUE(status.reached_termination());
  EXPECT_EQ(status.message, "part placed");
  EXPECT_EQ(status.system_path, "::" + limiter.get_name());
  EXPECT_NEAR(status.time, 0.3, 1e-12);
  EXPECT_EQ(limiter.get_output_port(0).Eval(simulator.get_context())[0], 3.0);  // the update was applied
}

TEST(SimulatorTest, AFailedUpdateThrowsAndLeavesTheStateUnchanged) {
  Limiter limiter(3, true);
  Simulator simulator(limiter);
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.AdvanceTo(10.0), std::runtime_error,
                                  "discrete update of system '::" + limiter.get_name() + "' failed at t = 0.2: vacuum lost");
  EXPECT_EQ(limiter.get_output_port(0).Eval(simulator.get_context())[0], 2.0);
}

TEST(SimulatorTest, TheMonitorCanEndOrAbortARun) {
  const Accumulator* acc = nullptr;
  auto diagram = CountingDiagram(0.1, 0.0, &acc);
  Simulator simulator(*diagram);
  simulator.set_monitor([&](const Context& c) {
    return diagram->get_output_port(0).Eval(c)[0] >= 5 ? EventStatus::ReachedTermination("enough")
                                                        : EventStatus::DidNothing();
  });
  SimulatorStatus status = simulator.AdvanceTo(100.0);
  EXPECT_TRUE(status.reached_termination());
  EXPECT_EQ(status.message, "enough");
  EXPECT_EQ(status.system_path, "");
  EXPECT_NEAR(status.time, 0.5, 1e-12);
  simulator.set_monitor([](const Context&) { return EventStatus::Failed("watchdog"); });
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.AdvanceTo(1.0), std::runtime_error, "the monitor failed at t = 0.6: watchdog");
  simulator.clear_monitor();
  status = simulator.AdvanceTo(1.0);
  EXPECT_FALSE(status.reached_termination());
  EXPECT_EQ(status.time, 1.0);
}

TEST(SimulatorTest, BadTimesAndRatesAreRejected) {
  const Accumulator* acc = nullptr;
  auto diagram = CountingDiagram(0.1, 0.0, &acc);
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.AdvanceTo(0.4), std::logic_error,
                                  "boundary time 0.4 is before the current time 0.5");
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.AdvanceTo(std::numeric_limits<double>::quiet_NaN()), std::logic_error,
                                  "boundary time is NaN");
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.set_target_realtime_rate(-1.0), std::logic_error, "finite and >= 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.set_target_realtime_rate(std::numeric_limits<double>::quiet_NaN()),
                                  std::logic_error, "finite and >= 0");
  EXPECT_EQ(simulator.get_target_realtime_rate(), 0.0);
  simulator.set_target_realtime_rate(1000.0);
  EXPECT_EQ(simulator.get_target_realtime_rate(), 1000.0);
  EXPECT_EQ(Count(simulator), 5.0);
}

TEST(SimulatorTest, RequiredRootInputsMustHaveValues) {
  Accumulator accumulator(2);
  Simulator simulator(accumulator);
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.Initialize(), std::logic_error,
                                  "required inputs of the simulated system have no value");
  TRACEPICK_EXPECT_THROWS_MESSAGE(simulator.AdvanceTo(1.0), std::logic_error, "input port 'u' (vector of size 2)");
  accumulator.get_input_port(0).FixValue(&simulator.get_mutable_context(), Eigen::Vector2d(1, 2));
  simulator.AdvanceTo(0.2);
  EXPECT_EQ(accumulator.get_output_port(0).Eval(simulator.get_context()), Eigen::Vector2d(2, 4));
}

TEST(SimulatorTest, TheContextMustBelongToTheSystem) {
  Accumulator a(1), b(1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(Simulator(a, b.CreateDefaultContext()), std::logic_error,
                                  "a context created for a different system");
}

TEST(SimulatorTest, PacedRunsReachTheSameState) {
  const Accumulator* acc = nullptr;
  auto diagram = CountingDiagram(0.01, 0.0, &acc);
  Simulator fast(*diagram), paced(*diagram);
  paced.set_target_realtime_rate(50.0);  // 0.1 s simulated in ~2 ms of wall time
  fast.AdvanceTo(0.1);
  paced.AdvanceTo(0.1);
  EXPECT_EQ(Count(fast), Count(paced));
  EXPECT_GT(paced.get_actual_realtime_rate(), 0.0);
}

}  // namespace
}  // namespace tracepick::systems
