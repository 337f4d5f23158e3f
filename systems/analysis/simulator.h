#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "tracepick/systems/analysis/simulator_status.h"
#include "tracepick/systems/framework/event_dispatcher.h"
#include "tracepick/systems/framework/system.h"

namespace tracepick::systems {

/// Advances a System (usually a Diagram) through time by handling its events. tracepick
/// systems have discrete and abstract state only, so time jumps from one event time to the next.
///
/// Initialize() — the "zeroth step", at the context's current time t0:
///   1. initialization unrestricted updates, then discrete updates, then publishes;
///   2. periodic publishes due at t0, then per-step publishes;
///   3. the monitor.
/// Each step of AdvanceTo(boundary), from time t:
///   1. unrestricted updates due at t (periodic, then per-step), committed together;
///   2. discrete updates due at t (periodic, then per-step), committed together;
///   3. time advances to t' = min(next periodic event time, boundary);
///   4. publishes due at t' (periodic, then per-step);
///   5. the monitor.
/// So a periodic discrete update at t computes the state that holds from t' on, as in Drake:
/// after AdvanceTo(k * period) a system with offset 0 has been updated k times.
/// Periodic events fire at offset + k * period (k = 0, 1, ...); event times closer than 1e-12
/// (relative) are handled in one step. Update handlers see the pre-update state of every system.
///
/// A handler or monitor that returns ReachedTermination ends AdvanceTo after the current step
/// (the returned status names it). A Failed status throws std::runtime_error naming the system,
/// time and message; a failed update leaves the state unchanged.
class Simulator {
 public:
  /// Simulates `system` in `context` (a new default context if null). The system must outlive
  /// the simulator.
  explicit Simulator(const System& system, std::unique_ptr<Context> context = nullptr);
  ~Simulator();

  SimulatorStatus Initialize();
  /// Advances to `boundary_time` (>= current time); calls Initialize() first if needed.
  SimulatorStatus AdvanceTo(double boundary_time);

  const System& get_system() const { return *system_; }
  const Context& get_context() const { return *context_; }
  /// Changing the time or state between calls is allowed; call Initialize() again if the
  /// initialization events should run again.
  Context& get_mutable_context() { return *context_; }
  std::unique_ptr<Context> release_context() { return std::move(context_); }

  /// Called after Initialize and after every step; may end the run early (ReachedTermination)
  /// or abort it (Failed).
  void set_monitor(std::function<EventStatus(const Context&)> monitor) { monitor_ = std::move(monitor); }
  void clear_monitor() { monitor_ = nullptr; }

  /// Paces the simulation to `rate` times wall-clock time (best effort: sleeps when ahead, never
  /// skips work when behind). 0 (the default) runs as fast as possible. Throws for negative or NaN.
  void set_target_realtime_rate(double rate);
  double get_target_realtime_rate() const { return target_realtime_rate_; }
  /// Simulated seconds per wall-clock second since Initialize (or the last rate change).
  double get_actual_realtime_rate() const;

  std::int64_t get_num_steps_taken() const { return num_steps_; }
  /// Number of dispatches (a time at which at least one handler of that kind ran).
  std::int64_t get_num_publishes() const { return num_publishes_; }
  std::int64_t get_num_discrete_updates() const { return num_discrete_updates_; }
  std::int64_t get_num_unrestricted_updates() const { return num_unrestricted_updates_; }
  void ResetStatistics();

 private:
  using EventList = std::vector<EventDispatcher::EventRef>;
  struct PerKind {
    EventList publish, discrete, unrestricted;
  };
  struct TimingGroup {
    double period;
    double offset;
    PerKind events;
  };

  void CollectEvents();
  void CheckRequiredInputs() const;
  double NextTriggerTime(const TimingGroup& group, double time) const;
  bool IsDueAt(const TimingGroup& group, double time) const;
  /// Runs the pending groups' and the extra list's events of one kind; throws on failure.
  EventStatus RunPhase(EventKind kind, const EventList* extra, std::int64_t* counter);
  void PaceRealtime();
  void ResetRealtimeClock();
  SimulatorStatus MakeStatus(const EventStatus& status) const;

  const System* system_;
  std::unique_ptr<Context> context_;
  std::unique_ptr<EventDispatcher> dispatcher_;
  PerKind initialization_;
  PerKind per_step_;
  std::vector<TimingGroup> groups_;
  std::vector<int> pending_;                   // groups due at the current time
  std::vector<const EventList*> phase_lists_;  // scratch, reserved
  std::function<EventStatus(const Context&)> monitor_;
  bool initialized_{false};

  double target_realtime_rate_{0.0};
  std::chrono::steady_clock::time_point wall_start_;
  double sim_start_{0.0};

  std::int64_t num_steps_{0};
  std::int64_t num_publishes_{0};
  std::int64_t num_discrete_updates_{0};
  std::int64_t num_unrestricted_updates_{0};
};

}  // namespace tracepick::systems
