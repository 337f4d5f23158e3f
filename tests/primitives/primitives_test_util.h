#pragma once

// Helpers shared by the primitives tests: an error-message matcher and two time-driven sources.

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/dependency_ticket.h"
#include "tracepick/systems/framework/leaf_output_port.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems::test {

/// Passes if `statement()` throws std::logic_error whose what() contains every one of
/// `substrings`; the failure message shows the actual text.
template <typename Statement>
::testing::AssertionResult ThrowsLogicError(Statement&& statement, const std::vector<std::string>& substrings) {
  try {
    statement();
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    for (const std::string& s : substrings) {
      if (what.find(s) == std::string::npos) {
        return ::testing::AssertionFailure() << "message \"" << what << "\" does not contain \"" << s << "\"";
      }
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a different exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw std::logic_error";
}

/// The prerequisites declared for output `index` of a leaf system.
inline const std::vector<DependencyTicket>& OutputPrerequisites(const System& system, int index) {
  return static_cast<const LeafOutputPort&>(system.get_output_port(index)).cache_entry().prerequisites();
}

/// y = [t]: a time-varying vector signal (depends on time only).
class ClockSource final : public LeafSystem {
 public:
  ClockSource() { DeclareVectorOutputPort("y", 1, &ClockSource::CalcY, {time_ticket()}); }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const { (*y)[0] = context.get_time(); }
};

/// Abstract int output round(t / tick): a time-varying abstract signal.
class TickSource final : public LeafSystem {
 public:
  explicit TickSource(double tick) : tick_(tick) {
    DeclareAbstractOutputPort("y", 0, &TickSource::CalcY, {time_ticket()});
  }

 private:
  void CalcY(const Context& context, int* y) const { *y = static_cast<int>(std::lround(context.get_time() / tick_)); }
  double tick_;
};

}  // namespace tracepick::systems::test
