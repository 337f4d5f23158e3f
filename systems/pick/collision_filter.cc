#include "tracepick/systems/pick/collision_filter.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace tracepick::pick {

CollisionFreeFilter::CollisionFreeFilter(std::shared_ptr<motion::CollisionChecker> checker,
                                         Eigen::VectorXd held_positions)
    : shared_(std::make_shared<Shared>()) {
  if (checker == nullptr) throw std::logic_error("CollisionFreeFilter: the collision checker is null");
  if (held_positions.size() > checker->num_positions()) {
    throw std::logic_error("CollisionFreeFilter: " + std::to_string(held_positions.size()) +
                           " held positions but the checker has only " + std::to_string(checker->num_positions()));
  }
  shared_->checker = std::move(checker);
  shared_->held = std::move(held_positions);
  shared_->q.resize(shared_->checker->num_positions());
}

bool CollisionFreeFilter::operator()(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Shared& s = *shared_;
  const int n = static_cast<int>(s.q.size());
  if (q.size() + s.held.size() != n) {
    throw std::logic_error("CollisionFreeFilter: a solution of " + std::to_string(q.size()) + " joints plus " +
                           std::to_string(s.held.size()) + " held positions does not fill the checker's " +
                           std::to_string(n) + " positions");
  }
  std::lock_guard<std::mutex> lock(s.mutex);
  s.q.head(q.size()) = q;
  s.q.tail(s.held.size()) = s.held;
  const bool free = !s.checker->IsInCollision(s.q);
  ++s.checked;
  if (!free) ++s.refused;
  return free;
}

int CollisionFreeFilter::num_checked() const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->checked;
}

int CollisionFreeFilter::num_refused() const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->refused;
}

}  // namespace tracepick::pick
