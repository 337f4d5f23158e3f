#include "tracepick/systems/analysis/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {
namespace {

bool NearlyEqual(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); }

std::string TimeText(double t) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.9g", t);
  return buffer;
}

}  // namespace

Simulator::Simulator(const System& system, std::unique_ptr<Context> context)
    : system_(&system), context_(context ? std::move(context) : system.CreateDefaultContext()) {
  system.ValidateContext(*context_);
  if (!context_->is_root()) throw std::logic_error("Simulator: the context must be a root context");
  CollectEvents();
}

Simulator::~Simulator() = default;

void Simulator::CollectEvents() {
  std::vector<std::pair<const LeafSystem*, Context*>> leaves;
  system_->GetLeafSystemsAndContexts(context_.get(), &leaves);
  dispatcher_ = std::make_unique<EventDispatcher>(leaves);
  const auto list_of = [](PerKind* lists, EventKind kind) -> EventList* {
    switch (kind) {
      case EventKind::kPublish: return &lists->publish;
      case EventKind::kDiscreteUpdate: return &lists->discrete;
      case EventKind::kUnrestrictedUpdate: return &lists->unrestricted;
    }
    return nullptr;
  };
  for (int leaf = 0; leaf < static_cast<int>(leaves.size()); ++leaf) {
    for (const Event& event : leaves[leaf].first->events()) {
      const EventDispatcher::EventRef ref{leaf, &event};
      switch (event.trigger) {
        case TriggerType::kInitialization: list_of(&initialization_, event.kind)->push_back(ref); break;
        case TriggerType::kPerStep: list_of(&per_step_, event.kind)->push_back(ref); break;
        case TriggerType::kForced: break;
        case TriggerType::kPeriodic: {
          auto group = std::find_if(groups_.begin(), groups_.end(), [&](const TimingGroup& g) {
            return g.period == event.period && g.offset == event.offset;
          });
          if (group == groups_.end()) {
            groups_.push_back({event.period, event.offset, {}});
            group = groups_.end() - 1;
          }
          list_of(&group->events, event.kind)->push_back(ref);
          break;
        }
      }
    }
  }
  pending_.reserve(groups_.size());
  phase_lists_.reserve(groups_.size() + 1);
}

void Simulator::CheckRequiredInputs() const {
  std::string missing;
  for (int i = 0; i < system_->num_input_ports(); ++i) {
    const InputPort& port = system_->get_input_port(i);
    if (port.is_required() && !port.HasValue(*context_)) missing += "\n  - " + port.GetFullDescription();
  }
  if (!missing.empty()) {
    throw std::logic_error("Simulator::Initialize: required inputs of the simulated system have no value (fix them "
                           "with FixValue before simulating):" + missing);
  }
}

double Simulator::NextTriggerTime(const TimingGroup& group, double time) const {
  if (time < group.offset && !NearlyEqual(time, group.offset)) return group.offset;
  double k = std::floor((time - group.offset) / group.period);
  double next = group.offset + k * group.period;
  while (next < time || NearlyEqual(next, time)) {
    k += 1.0;
    next = group.offset + k * group.period;
  }
  return next;
}

bool Simulator::IsDueAt(const TimingGroup& group, double time) const {
  const double k = std::round((time - group.offset) / group.period);
  return k >= 0.0 && NearlyEqual(group.offset + k * group.period, time);
}

EventStatus Simulator::RunPhase(EventKind kind, const EventList* extra, std::int64_t* counter) {
  phase_lists_.clear();
  bool any = false;
  const auto add = [&](const EventList* list) {
    if (list->empty()) return;
    phase_lists_.push_back(list);
    any = true;
  };
  for (int g : pending_) {
    const PerKind& events = groups_[g].events;
    add(kind == EventKind::kPublish ? &events.publish
        : kind == EventKind::kDiscreteUpdate ? &events.discrete
                                             : &events.unrestricted);
  }
  if (extra != nullptr) add(extra);
  if (!any) return EventStatus::DidNothing();
  ++*counter;
  EventStatus status = dispatcher_->Dispatch(kind, phase_lists_.data(), static_cast<int>(phase_lists_.size()));
  if (status.failed()) {
    throw std::runtime_error(std::string("Simulator: ") + to_string(kind) + " of system '" + status.system_path() +
                             "' failed at t = " + TimeText(context_->get_time()) + ": " + status.message());
  }
  return status;
}

SimulatorStatus Simulator::MakeStatus(const EventStatus& status) const {
  SimulatorStatus result;
  result.time = context_->get_time();
  if (status.reached_termination()) {
    result.reason = SimulatorStatus::Reason::kReachedTerminationCondition;
    result.system_path = status.system_path();
    result.message = status.message();
  }
  return result;
}

SimulatorStatus Simulator::Initialize() {
  CheckRequiredInputs();
  const double t0 = context_->get_time();
  pending_.clear();
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
    if (IsDueAt(groups_[g], t0)) pending_.push_back(g);
  }
  EventStatus status = EventStatus::DidNothing();
  // Initialization events run on their own, without the periodic ones due at t0.
  std::vector<int> due_at_t0;
  due_at_t0.swap(pending_);
  status.KeepMoreSevere(RunPhase(EventKind::kUnrestrictedUpdate, &initialization_.unrestricted,
                                 &num_unrestricted_updates_));
  status.KeepMoreSevere(RunPhase(EventKind::kDiscreteUpdate, &initialization_.discrete, &num_discrete_updates_));
  status.KeepMoreSevere(RunPhase(EventKind::kPublish, &initialization_.publish, &num_publishes_));
  pending_.swap(due_at_t0);
  status.KeepMoreSevere(RunPhase(EventKind::kPublish, &per_step_.publish, &num_publishes_));
  if (monitor_) {
    EventStatus monitored = monitor_(*context_);
    if (monitored.failed()) {
      throw std::runtime_error("Simulator: the monitor failed at t = " + TimeText(t0) + ": " + monitored.message());
    }
    status.KeepMoreSevere(monitored);
  }
  initialized_ = true;
  ResetRealtimeClock();
  return MakeStatus(status);
}

SimulatorStatus Simulator::AdvanceTo(double boundary_time) {
  if (std::isnan(boundary_time)) throw std::logic_error("Simulator::AdvanceTo: the boundary time is NaN");
  if (!initialized_) {
    SimulatorStatus status = Initialize();
    if (status.reached_termination()) return status;
  }
  if (boundary_time < context_->get_time()) {
    throw std::logic_error("Simulator::AdvanceTo: boundary time " + TimeText(boundary_time) +
                           " is before the current time " + TimeText(context_->get_time()));
  }
  while (context_->get_time() < boundary_time) {
    EventStatus status = EventStatus::DidNothing();
    status.KeepMoreSevere(RunPhase(EventKind::kUnrestrictedUpdate, &per_step_.unrestricted, &num_unrestricted_updates_));
    status.KeepMoreSevere(RunPhase(EventKind::kDiscreteUpdate, &per_step_.discrete, &num_discrete_updates_));

    const double now = context_->get_time();
    double next = std::numeric_limits<double>::infinity();
    for (const TimingGroup& group : groups_) next = std::min(next, NextTriggerTime(group, now));
    const double step_end = std::min(next, boundary_time);
    pending_.clear();
    for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
      if (NearlyEqual(NextTriggerTime(groups_[g], now), step_end)) pending_.push_back(g);
    }
    context_->SetTime(NearlyEqual(step_end, boundary_time) ? boundary_time : step_end);

    status.KeepMoreSevere(RunPhase(EventKind::kPublish, &per_step_.publish, &num_publishes_));
    if (monitor_) {
      EventStatus monitored = monitor_(*context_);
      if (monitored.failed()) {
        throw std::runtime_error("Simulator: the monitor failed at t = " + TimeText(context_->get_time()) + ": " +
                                 monitored.message());
      }
      status.KeepMoreSevere(monitored);
    }
    ++num_steps_;
    if (target_realtime_rate_ > 0.0) PaceRealtime();
    if (status.reached_termination()) return MakeStatus(status);
  }
  return MakeStatus(EventStatus::DidNothing());
}

void Simulator::set_target_realtime_rate(double rate) {
  if (!(rate >= 0.0) || !std::isfinite(rate)) {
    throw std::logic_error("Simulator::set_target_realtime_rate: the rate must be finite and >= 0, got " +
                           TimeText(rate));
  }
  target_realtime_rate_ = rate;
  ResetRealtimeClock();
}

void Simulator::ResetRealtimeClock() {
  wall_start_ = std::chrono::steady_clock::now();
  sim_start_ = context_->get_time();
}

void Simulator::PaceRealtime() {
  const double sim_elapsed = context_->get_time() - sim_start_;
  const auto target = wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(sim_elapsed / target_realtime_rate_));
  std::this_thread::sleep_until(target);
}

double Simulator::get_actual_realtime_rate() const {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  return wall > 0.0 ? (context_->get_time() - sim_start_) / wall : 0.0;
}

void Simulator::ResetStatistics() {
  num_steps_ = 0;
  num_publishes_ = 0;
  num_discrete_updates_ = 0;
  num_unrestricted_updates_ = 0;
}

}  // namespace tracepick::systems
