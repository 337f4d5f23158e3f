#pragma once

#include <vector>

namespace tracepick::systems {

/// One node of a context's invalidation graph: a value source (time, a state group, parameters,
/// an input port) or a cache entry. Changing a source pushes "stale" to its subscribers.
///
/// Propagation stops at a cache entry that is already stale: a cache entry is only ever made
/// fresh by recomputing it, which first makes everything it depends on fresh, so "stale" implies
/// "every downstream cache entry is stale too". That keeps invalidation proportional to the
/// number of fresh values downstream, not to the size of the diagram.
class DependencyTracker {
 public:
  explicit DependencyTracker(bool is_cache_entry = false) : is_cache_entry_(is_cache_entry) {}
  DependencyTracker(const DependencyTracker&) = delete;
  DependencyTracker& operator=(const DependencyTracker&) = delete;

  /// Marks this (if a cache entry) and everything downstream stale.
  void Invalidate() {
    if (is_cache_entry_) {
      if (stale_) return;
      stale_ = true;
    }
    NotifySubscribers();
  }
  void NotifySubscribers() {
    for (DependencyTracker* subscriber : subscribers_) subscriber->Invalidate();
  }

  void Subscribe(DependencyTracker* subscriber) { subscribers_.push_back(subscriber); }
  const std::vector<DependencyTracker*>& subscribers() const { return subscribers_; }

  bool is_stale() const { return stale_; }
  void set_fresh() { stale_ = false; }
  void set_stale() { stale_ = true; }

 private:
  std::vector<DependencyTracker*> subscribers_;
  bool is_cache_entry_;
  bool stale_{true};
};

}  // namespace tracepick::systems
