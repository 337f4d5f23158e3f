#include "tracepick/systems/motion/collision/allowed_collision_matrix.h"

#include <iterator>
#include <stdexcept>

namespace tracepick::motion {

const char* to_string(AllowedCollisionReason reason) {
  switch (reason) {
    case AllowedCollisionReason::kAdjacent: return "adjacent";
    case AllowedCollisionReason::kRigid: return "rigid";
    case AllowedCollisionReason::kAttached: return "attached";
    case AllowedCollisionReason::kAlways: return "always";
    case AllowedCollisionReason::kNever: return "never";
    case AllowedCollisionReason::kUser: return "user";
  }
  return "?";
}

std::pair<std::string, std::string> AllowedCollisionMatrix::Key(const std::string& a, const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

void AllowedCollisionMatrix::Allow(const std::string& a, const std::string& b, AllowedCollisionReason reason) {
  if (a.empty() || b.empty()) throw std::logic_error("AllowedCollisionMatrix: a body name is empty");
  if (a == b) throw std::logic_error("AllowedCollisionMatrix: pair '" + a + "' with itself (a body is never checked against itself)");
  pairs_.emplace(Key(a, b), reason);
}

bool AllowedCollisionMatrix::Disallow(const std::string& a, const std::string& b) { return pairs_.erase(Key(a, b)) > 0; }

void AllowedCollisionMatrix::RemoveAll(const std::string& name) {
  for (auto it = pairs_.begin(); it != pairs_.end();) {
    it = (it->first.first == name || it->first.second == name) ? pairs_.erase(it) : std::next(it);
  }
}

bool AllowedCollisionMatrix::IsAllowed(const std::string& a, const std::string& b) const {
  return pairs_.count(Key(a, b)) > 0;
}

std::vector<AllowedCollisionMatrix::Entry> AllowedCollisionMatrix::entries() const {
  std::vector<Entry> out;
  out.reserve(pairs_.size());
  for (const auto& [key, reason] : pairs_) out.push_back(Entry{key.first, key.second, reason});
  return out;
}

}  // namespace tracepick::motion
