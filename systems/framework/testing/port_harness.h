#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "tracepick/systems/framework/system.h"

namespace tracepick::systems::testing {

/// Tests one block (or diagram) at its ports in a few lines:
///
///   Gain gain(2.0, 3);
///   PortHarness h(gain);
///   h.Fix("u", Eigen::Vector3d(1, 2, 3));
///   EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(2, 4, 6)));
///
/// Ports are named; an unknown name throws std::logic_error listing the system's ports.
/// Update/Publish run every periodic and per-step handler of that kind once, at the context's
/// current time, with the framework's semantics (simultaneous, committed together).
class PortHarness {
 public:
  explicit PortHarness(const System& system);
  ~PortHarness();

  const System& system() const { return *system_; }
  Context& context() { return *context_; }
  const Context& context() const { return *context_; }

  /// Fixes input `input` (Eigen vector or number for vector ports, any T for abstract ports).
  template <typename V>
  PortHarness& Fix(std::string_view input, const V& value) {
    system_->GetInputPort(input).FixValue(context_.get(), value);
    return *this;
  }
  const Eigen::VectorXd& EvalVector(std::string_view output) { return system_->GetOutputPort(output).Eval(*context_); }
  template <typename T>
  const T& Eval(std::string_view output) {
    return system_->GetOutputPort(output).Eval<T>(*context_);
  }

  PortHarness& SetTime(double time);
  /// Runs initialization events (unrestricted, discrete, publish).
  EventStatus Initialize();
  /// Runs every periodic and per-step discrete-update handler once and commits.
  EventStatus DiscreteUpdate();
  /// Runs every periodic and per-step unrestricted-update handler once and commits.
  EventStatus UnrestrictedUpdate();
  /// Runs every periodic and per-step publish handler once.
  EventStatus Publish();

 private:
  EventStatus Run(EventKind kind, bool initialization);

  const System* system_;
  std::unique_ptr<Context> context_;
};

/// Passes if `actual` and `expected` have the same size and differ by at most `tolerance` in
/// every element; the failure message shows both vectors and the worst element.
::testing::AssertionResult VectorNear(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected,
                                      double tolerance = 1e-12);
/// VectorNear on output port `output`, naming the port and system on failure.
::testing::AssertionResult OutputNear(PortHarness& harness, std::string_view output, const Eigen::VectorXd& expected,
                                      double tolerance = 1e-12);

}  // namespace tracepick::systems::testing
