#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tracepick::motion {

/// Why a pair of collision bodies is never checked.
enum class AllowedCollisionReason {
  kAdjacent,  ///< parent and child through a joint (frames without geometry skipped)
  kRigid,     ///< joined by fixed joints only: their relative pose never changes
  kAttached,  ///< an attached object and the link (or rigid group) that carries it
  kAlways,    ///< in collision in >= 95% of random configurations (sampling pass)
  kNever,     ///< in collision in none of the random configurations (sampling pass)
  kUser,      ///< added by the user
};

/// "adjacent", "rigid", "attached", "always", "never" or "user".
const char* to_string(AllowedCollisionReason reason);

/// A set of unordered pairs of body names (robot links, environment or attached objects) whose
/// collisions are ignored, each with the reason it was added (like MoveIt's SRDF
/// <disable_collisions>). Names are not checked here: CollisionChecker checks them against its
/// bodies when the matrix is handed to it.
class AllowedCollisionMatrix {
 public:
  struct Entry {
    std::string a;
    std::string b;
    AllowedCollisionReason reason = AllowedCollisionReason::kUser;
  };

  /// Adds {a, b} (order does not matter); an existing pair keeps its first reason.
  /// std::logic_error when a == b or a name is empty.
  void Allow(const std::string& a, const std::string& b, AllowedCollisionReason reason = AllowedCollisionReason::kUser);
  /// Removes {a, b}; returns whether it was there.
  bool Disallow(const std::string& a, const std::string& b);
  /// Removes every pair that names `name`.
  void RemoveAll(const std::string& name);
  bool IsAllowed(const std::string& a, const std::string& b) const;
  int size() const { return static_cast<int>(pairs_.size()); }
  bool empty() const { return pairs_.empty(); }
  /// All pairs, sorted by (a, b) with a < b.
  std::vector<Entry> entries() const;

 private:
  static std::pair<std::string, std::string> Key(const std::string& a, const std::string& b);

  std::map<std::pair<std::string, std::string>, AllowedCollisionReason> pairs_;
};

}  // namespace tracepick::motion
