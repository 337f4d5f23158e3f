#include "tracepick/systems/framework/testing/port_harness.h"

#include <sstream>

#include "tracepick/systems/framework/event_dispatcher.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems::testing {
namespace {

std::string Format(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out.precision(12);
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << "]";
  return out.str();
}

}  // namespace

PortHarness::PortHarness(const System& system) : system_(&system), context_(system.CreateDefaultContext()) {}

PortHarness::~PortHarness() = default;

PortHarness& PortHarness::SetTime(double time) {
  context_->SetTime(time);
  return *this;
}

EventStatus PortHarness::Run(EventKind kind, bool initialization) {
  std::vector<std::pair<const LeafSystem*, Context*>> leaves;
  system_->GetLeafSystemsAndContexts(context_.get(), &leaves);
  std::vector<EventDispatcher::EventRef> events;
  for (int i = 0; i < static_cast<int>(leaves.size()); ++i) {
    for (const Event& event : leaves[i].first->events()) {
      if (event.kind != kind) continue;
      const bool wanted = initialization ? event.trigger == TriggerType::kInitialization
                                         : (event.trigger == TriggerType::kPeriodic ||
                                            event.trigger == TriggerType::kPerStep);
      if (wanted) events.push_back({i, &event});
    }
  }
  EventDispatcher dispatcher(leaves);
  return dispatcher.Dispatch(kind, {&events});
}

EventStatus PortHarness::Initialize() {
  EventStatus status = Run(EventKind::kUnrestrictedUpdate, true);
  status.KeepMoreSevere(Run(EventKind::kDiscreteUpdate, true));
  status.KeepMoreSevere(Run(EventKind::kPublish, true));
  return status;
}

EventStatus PortHarness::DiscreteUpdate() { return Run(EventKind::kDiscreteUpdate, false); }
EventStatus PortHarness::UnrestrictedUpdate() { return Run(EventKind::kUnrestrictedUpdate, false); }
EventStatus PortHarness::Publish() { return Run(EventKind::kPublish, false); }

::testing::AssertionResult VectorNear(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected,
                                      double tolerance) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << "size " << actual.size() << " != expected size " << expected.size()
                                         << ": actual " << Format(actual) << ", expected " << Format(expected);
  }
  Eigen::Index worst = 0;
  double worst_error = 0.0;
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    const double error = std::abs(actual[i] - expected[i]);
    if (!(error <= worst_error)) {  // also catches NaN
      worst_error = error;
      worst = i;
    }
  }
  if (actual.size() > 0 && !(worst_error <= tolerance)) {
    return ::testing::AssertionFailure() << "element " << worst << " differs by " << worst_error << " > tolerance "
                                         << tolerance << ": actual " << Format(actual) << ", expected "
                                         << Format(expected);
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult OutputNear(PortHarness& harness, std::string_view output, const Eigen::VectorXd& expected,
                                      double tolerance) {
  const OutputPort& port = harness.system().GetOutputPort(output);
  ::testing::AssertionResult result = VectorNear(port.Eval(harness.context()), expected, tolerance);
  if (!result) return ::testing::AssertionFailure() << port.GetFullDescription() << ": " << result.message();
  return result;
}

}  // namespace tracepick::systems::testing
