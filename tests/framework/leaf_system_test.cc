#include "tracepick/systems/framework/leaf_system.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/tests/framework/test_systems.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::systems {
namespace {

using test::Accumulator;
using test::CountingGain;
using testing::OutputNear;
using testing::PortHarness;

TEST(LeafSystemTest, EvaluatesAnOutputFromAFixedInput) {
  CountingGain gain(2.0, 3);
  PortHarness h(gain);
  h.Fix("u", Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(2, 4, 6)));
  EXPECT_EQ(gain.num_input_ports(), 1);
  EXPECT_EQ(gain.GetOutputPort("y").size(), 3);
  EXPECT_TRUE(gain.HasDirectFeedthrough(0, 0));
}

TEST(LeafSystemTest, CachesOutputsUntilAPrerequisiteChanges) {
  std::atomic<int> calls{0};
  CountingGain gain(2.0, 2, &calls);
  auto context = gain.CreateDefaultContext();
  gain.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1, 1));
  gain.get_output_port(0).Eval(*context);
  gain.get_output_port(0).Eval(*context);
  EXPECT_EQ(calls, 1);
  context->SetTime(5.0);  // the output does not depend on time
  gain.get_output_port(0).Eval(*context);
  EXPECT_EQ(calls, 1);
  gain.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(3, 4));
  EXPECT_EQ(gain.get_output_port(0).Eval(*context), Eigen::Vector2d(6, 8));
  EXPECT_EQ(calls, 2);
}

TEST(LeafSystemTest, DefaultPrerequisitesIncludeTime) {
  std::atomic<int> calls{0};
  CountingGain gain(1.0, 1, &calls, /*narrow_prerequisites=*/false);
  auto context = gain.CreateDefaultContext();
  gain.get_input_port(0).FixValue(context.get(), 1.0);
  gain.get_output_port(0).Eval(*context);
  context->SetTime(1.0);
  gain.get_output_port(0).Eval(*context);
  EXPECT_EQ(calls, 2);
}

TEST(LeafSystemTest, DisabledCachingRecomputesAndGivesIdenticalResults) {
  std::atomic<int> calls{0};
  CountingGain gain(-1.5, 2, &calls);
  auto cached = gain.CreateDefaultContext();
  auto uncached = gain.CreateDefaultContext();
  uncached->DisableCaching();
  EXPECT_TRUE(uncached->is_cache_disabled());
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector2d u(i, 2.0 * i - 1);
    gain.get_input_port(0).FixValue(cached.get(), u);
    gain.get_input_port(0).FixValue(uncached.get(), u);
    EXPECT_EQ(gain.get_output_port(0).Eval(*cached), gain.get_output_port(0).Eval(*uncached));
  }
  calls = 0;
  gain.get_output_port(0).Eval(*uncached);
  gain.get_output_port(0).Eval(*uncached);
  EXPECT_EQ(calls, 2);
  uncached->EnableCaching();
  gain.get_output_port(0).Eval(*uncached);
  gain.get_output_port(0).Eval(*uncached);
  EXPECT_EQ(calls, 3);
}

TEST(LeafSystemTest, StateOutputDependsOnStateOnly) {
  Accumulator accumulator(2);
  EXPECT_FALSE(accumulator.HasDirectFeedthrough(0, 0));
  PortHarness h(accumulator);
  h.Fix("u", Eigen::Vector2d(1, -1));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(h.DiscreteUpdate().succeeded());
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(1, -1)));
  h.DiscreteUpdate();
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(2, -2)));
  h.context().SetDiscreteState(Eigen::Vector2d(10, 10));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(10, 10)));
  h.context().get_mutable_discrete_state(0)[1] = 3;
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(10, 3)));
}

class Everything final : public LeafSystem {
 public:
  Everything() {
    DeclareVectorInputPort("u", 1);
    gain_ = DeclareNumericParameter(Eigen::VectorXd::Constant(1, 3.0));
    label_ = DeclareAbstractParameter(std::string("part"));
    count_ = DeclareAbstractState(0);
    scaled_ = DeclareCacheEntry<double>(
        "scaled input", 0.0,
        [this](const Context& c, double* out) {
          *out = c.get_numeric_parameter(gain_)[0] * get_input_port(0).Eval(c)[0];
        },
        {input_port_ticket(0), all_parameters_ticket()});
    DeclareVectorOutputPort(
        "y", 1, [this](const Context& c, Eigen::VectorXd* y) { (*y)[0] = EvalCacheEntry<double>(c, scaled_) + 1; },
        {cache_entry_ticket(scaled_)});
    DeclareAbstractOutputPort<std::string>(
        "label",
        std::string(),
        [this](const Context& c, std::string* out) {
          *out = c.get_abstract_parameter<std::string>(label_) + "#" +
                 std::to_string(c.get_abstract_state<int>(count_));
        },
        {all_parameters_ticket(), abstract_state_ticket()});
    DeclarePerStepUnrestrictedUpdateEvent(&Everything::Count);
    DeclareForcedPublishEvent(&Everything::Fail);
    DeclareInitializationUnrestrictedUpdateEvent(&Everything::Start);
  }
  int gain_, label_, count_, scaled_;

 private:
  void Count(const Context&, State* next) const { ++next->get_mutable_abstract_value<int>(count_); }
  void Start(const Context&, State* next) const { next->get_mutable_abstract_value<int>(count_) = 100; }
  EventStatus Fail(const Context&) const { return EventStatus::Failed("forced failure"); }
};

TEST(LeafSystemTest, ParametersCacheEntriesAbstractStateAndEvents) {
  Everything system;
  PortHarness h(system);
  h.Fix("u", 2.0);
  EXPECT_TRUE(OutputNear(h, "y", Eigen::VectorXd::Constant(1, 7.0)));
  EXPECT_TRUE(system.HasDirectFeedthrough(0, 0));  // through the cache entry
  EXPECT_FALSE(system.HasDirectFeedthrough(0, 1));
  h.context().get_mutable_numeric_parameter(system.gain_)[0] = 10.0;
  EXPECT_TRUE(OutputNear(h, "y", Eigen::VectorXd::Constant(1, 21.0)));
  EXPECT_EQ(h.Eval<std::string>("label"), "part#0");
  h.UnrestrictedUpdate();
  h.UnrestrictedUpdate();
  EXPECT_EQ(h.Eval<std::string>("label"), "part#2");
  h.Initialize();
  EXPECT_EQ(h.Eval<std::string>("label"), "part#100");
  h.context().get_mutable_abstract_parameter<std::string>(system.label_) = "gear";
  EXPECT_EQ(h.Eval<std::string>("label"), "gear#100");
  const EventStatus status = system.ForcedPublish(h.context());
  EXPECT_TRUE(status.failed());
  EXPECT_EQ(status.message(), "forced failure");
  EXPECT_EQ(status.system_path(), "::" + system.get_name());
  system.SetDefaultContext(&h.context());
  EXPECT_EQ(h.Eval<std::string>("label"), "part#0");
  EXPECT_TRUE(OutputNear(h, "y", Eigen::VectorXd::Constant(1, 7.0)));
}

class ForcedUpdates final : public LeafSystem {
 public:
  ForcedUpdates() {
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, 1.0));
    DeclareStateOutputPort("x", 0);
    DeclareForcedDiscreteUpdateEvent(&ForcedUpdates::Double);
    DeclareForcedDiscreteUpdateEvent(&ForcedUpdates::AddOne);
  }

 private:
  // Both handlers see the same copy: Double writes 2x, AddOne then adds to that copy.
  void Double(const Context& c, DiscreteValues* next) const {
    next->get_mutable_value(0) = 2 * c.get_discrete_state(0);
  }
  void AddOne(const Context&, DiscreteValues* next) const { next->get_mutable_value(0)[0] += 1; }
};

TEST(LeafSystemTest, ForcedDiscreteUpdatesShareOneCopyAndCommit) {
  ForcedUpdates system;
  auto context = system.CreateDefaultContext();
  EXPECT_TRUE(system.ForcedDiscreteUpdate(context.get()).succeeded());
  EXPECT_EQ(system.get_output_port(0).Eval(*context)[0], 3.0);
  EXPECT_TRUE(system.ForcedUnrestrictedUpdate(context.get()).severity() == EventStatus::Severity::kDidNothing);
}

class Misdeclared final : public LeafSystem {
 public:
  enum class Mistake { kDuplicateInput, kEmptyName, kNanPeriod, kZeroPeriod, kNegativeOffset, kEmptyPrerequisites,
                       kUnknownInputTicket, kUnknownCacheTicket, kNegativeSize, kBadStateGroup };
  explicit Misdeclared(Mistake mistake) {
    DeclareVectorInputPort("u", 1);
    DeclareDiscreteState(1);
    const auto noop = [](const Context&, Eigen::VectorXd*) {};
    switch (mistake) {
      case Mistake::kDuplicateInput: DeclareVectorInputPort("u", 2); break;
      case Mistake::kEmptyName: DeclareVectorOutputPort("", 1, noop); break;
      case Mistake::kNanPeriod:
        DeclarePeriodicDiscreteUpdateEvent(std::numeric_limits<double>::quiet_NaN(), 0.0, &Misdeclared::Update);
        break;
      case Mistake::kZeroPeriod: DeclarePeriodicDiscreteUpdateEvent(0.0, 0.0, &Misdeclared::Update); break;
      case Mistake::kNegativeOffset: DeclarePeriodicDiscreteUpdateEvent(0.1, -1.0, &Misdeclared::Update); break;
      case Mistake::kEmptyPrerequisites: DeclareVectorOutputPort("y", 1, noop, {}); break;
      case Mistake::kUnknownInputTicket: DeclareVectorOutputPort("y", 1, noop, {input_port_ticket(3)}); break;
      case Mistake::kUnknownCacheTicket: DeclareVectorOutputPort("y", 1, noop, {cache_entry_ticket(9)}); break;
      case Mistake::kNegativeSize: DeclareVectorInputPort("v", -2); break;
      case Mistake::kBadStateGroup: DeclareStateOutputPort("x", 4); break;
    }
  }

 private:
  void Update(const Context&, DiscreteValues*) const {}
};

TEST(LeafSystemTest, BadDeclarationsThrowWithNames) {
  using M = Misdeclared::Mistake;
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kDuplicateInput}, std::logic_error, "already has an input port named 'u'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kEmptyName}, std::logic_error, "port name must not be empty");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kNanPeriod}, std::logic_error, "period must be positive and finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kZeroPeriod}, std::logic_error, "period must be positive and finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kNegativeOffset}, std::logic_error, "offset must be finite and non-negative");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kEmptyPrerequisites}, std::logic_error, "prerequisite list is empty");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kUnknownInputTicket}, std::logic_error, "input_port_ticket(3)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kUnknownCacheTicket}, std::logic_error, "cache_entry_ticket(9)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kNegativeSize}, std::logic_error, "size must be >= 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Misdeclared{M::kBadStateGroup}, std::logic_error, "no discrete state group 4");
}

class LateDeclarer final : public LeafSystem {
 public:
  LateDeclarer() { DeclareVectorInputPort("u", 1); }
  void AddAnotherInput() { DeclareVectorInputPort("v", 1); }
};

TEST(LeafSystemTest, CannotChangeAfterAContextExists) {
  LateDeclarer system;
  system.CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(system.AddAnotherInput(), std::logic_error, "can no longer change");
  EXPECT_EQ(system.num_input_ports(), 1);
}

class Resizer final : public LeafSystem {
 public:
  Resizer() {
    DeclareVectorOutputPort("y", 3, [](const Context&, Eigen::VectorXd* y) { y->resize(2); }, {nothing_ticket()});
  }
};

TEST(LeafSystemTest, ACalcThatResizesItsOutputIsReported) {
  Resizer system;
  auto context = system.CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(system.get_output_port(0).Eval(*context), std::logic_error,
                                  "declared with size 3 but its calc produced a vector of size 2");
}

class SelfReader final : public LeafSystem {
 public:
  SelfReader() {
    DeclareVectorOutputPort(
        "y", 1, [this](const Context& c, Eigen::VectorXd* y) { *y = get_output_port(0).Eval(c); },
        {nothing_ticket()});
  }
};

TEST(LeafSystemTest, ACalcThatNeedsItsOwnResultIsReportedNotRecursedForever) {
  SelfReader system;
  auto context = system.CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(system.get_output_port(0).Eval(*context), std::logic_error,
                                  "depends on its own result");
}

TEST(LeafSystemTest, PortLookupErrorsListTheValidNames) {
  CountingGain gain(1.0, 1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain.GetInputPort("x"), std::logic_error, "no input port named 'x'; its input ports are 'u'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain.GetOutputPort("x"), std::logic_error, "its output ports are 'y'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain.get_input_port(2), std::logic_error, "index 2 is out of range");
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain.get_output_port(-1), std::logic_error, "index -1 is out of range");
  Accumulator accumulator(1);
  EXPECT_NO_THROW(accumulator.get_output_port());
  Everything everything;
  TRACEPICK_EXPECT_THROWS_MESSAGE(everything.get_output_port(), std::logic_error, "not exactly one");
}

}  // namespace
}  // namespace tracepick::systems
