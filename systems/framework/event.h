#pragma once

#include <functional>
#include <string>

#include "tracepick/systems/framework/event_status.h"
#include "tracepick/systems/framework/state.h"

namespace tracepick::systems {

class Context;

/// When an event fires. See Simulator for the order in which a step handles them.
enum class TriggerType {
  kInitialization,  ///< once, in Simulator::Initialize()
  kPeriodic,        ///< at offset + k * period, k = 0, 1, 2, ...
  kPerStep,         ///< at every simulator step
  kForced,          ///< only when called explicitly (System::ForcedPublish, ...)
};

/// What an event may change.
enum class EventKind {
  kPublish,             ///< reads a const context (logging, sending to hardware)
  kDiscreteUpdate,      ///< writes the next discrete state
  kUnrestrictedUpdate,  ///< writes the next discrete and abstract state
};

using PublishHandler = std::function<EventStatus(const Context&)>;
using DiscreteUpdateHandler = std::function<EventStatus(const Context&, DiscreteValues*)>;
using UnrestrictedUpdateHandler = std::function<EventStatus(const Context&, State*)>;

/// One declared event of a LeafSystem. Exactly one handler (the one matching `kind`) is set.
/// Update handlers receive a copy of the current state to modify; the framework commits it
/// after every update handler due at that time has run, so all systems see the same pre-update
/// state (simultaneous updates).
struct Event {
  EventKind kind;
  TriggerType trigger;
  double period{0.0};
  double offset{0.0};
  PublishHandler publish;
  DiscreteUpdateHandler discrete_update;
  UnrestrictedUpdateHandler unrestricted_update;
};

const char* to_string(TriggerType trigger);
const char* to_string(EventKind kind);

}  // namespace tracepick::systems
