#pragma once

#include <string>
#include <utility>

namespace tracepick::systems {

/// What an event handler (or a Simulator monitor) reports. Severities are ordered, so a
/// dispatcher that runs several handlers keeps the most severe one.
class EventStatus {
 public:
  enum class Severity { kDidNothing = 0, kSucceeded = 1, kReachedTermination = 2, kFailed = 3 };

  static EventStatus DidNothing() { return EventStatus(Severity::kDidNothing, {}); }
  static EventStatus Succeeded() { return EventStatus(Severity::kSucceeded, {}); }
  /// Ends the simulation normally (an episode is done); the Simulator returns early.
  static EventStatus ReachedTermination(std::string message) {
    return EventStatus(Severity::kReachedTermination, std::move(message));
  }
  /// Something went wrong; the Simulator throws std::runtime_error with this message.
  static EventStatus Failed(std::string message) { return EventStatus(Severity::kFailed, std::move(message)); }

  Severity severity() const { return severity_; }
  const std::string& message() const { return message_; }
  /// Path name of the system whose handler produced this status ("" for a monitor).
  const std::string& system_path() const { return system_path_; }
  void set_system_path(std::string path) { system_path_ = std::move(path); }

  bool succeeded() const { return severity_ <= Severity::kSucceeded; }
  bool reached_termination() const { return severity_ == Severity::kReachedTermination; }
  bool failed() const { return severity_ == Severity::kFailed; }

  /// Keeps whichever of this and `other` is more severe (the first one on ties).
  void KeepMoreSevere(const EventStatus& other) {
    if (other.severity_ > severity_) *this = other;
  }

 private:
  EventStatus(Severity severity, std::string message) : severity_(severity), message_(std::move(message)) {}

  Severity severity_;
  std::string message_;
  std::string system_path_;
};

}  // namespace tracepick::systems
