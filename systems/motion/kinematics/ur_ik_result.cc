#include "tracepick/systems/motion/kinematics/ur_ik_result.h"

#include <stdexcept>
#include <string>

namespace tracepick::motion {

const char* to_string(UrIkStatus status) {
  switch (status) {
    case UrIkStatus::kSolved: return "solved";
    case UrIkStatus::kInvalidTarget: return "invalid target";
    case UrIkStatus::kTooCloseToBaseAxis: return "too close to the base axis";
    case UrIkStatus::kOutOfReach: return "out of reach";
    case UrIkStatus::kOutsideJointLimits: return "outside joint limits";
    case UrIkStatus::kNotConverged: return "not converged";
  }
  return "?";
}

const char* UrIkResult::reason() const {
  switch (status_) {
    case UrIkStatus::kSolved:
      return "solved";
    case UrIkStatus::kInvalidTarget:
      return "the target pose has non-finite entries or its rotation is not orthonormal";
    case UrIkStatus::kTooCloseToBaseAxis:
      return "the wrist centre is closer to the base axis than the shoulder offset d4 (inside the shoulder-singularity "
             "cylinder), which no configuration reaches";
    case UrIkStatus::kOutOfReach:
      return "the wrist centre is out of the arm's reach (too far from, or too close to, the shoulder)";
    case UrIkStatus::kOutsideJointLimits:
      return "every analytic solution is outside the joint limits";
    case UrIkStatus::kNotConverged:
      return "no solution of the calibrated model reached the tolerance";
  }
  return "?";
}

const UrIkSolution& UrIkResult::at(int i) const {
  if (i < 0 || i >= size_) {
    throw std::logic_error("UrIkResult::at(" + std::to_string(i) + "): the result has " + std::to_string(size_) +
                           " solutions");
  }
  return solutions_[i];
}

const UrIkSolution& UrIkResult::best() const {
  if (size_ == 0) throw std::logic_error(std::string("UrIkResult::best(): no solution: ") + reason());
  return solutions_[0];
}

}  // namespace tracepick::motion
