#include "tracepick/systems/motion/ik/numeric_ik_result.h"

namespace tracepick::motion {

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved: return "solved";
    case IkStatus::kInvalidTarget: return "invalid target";
    case IkStatus::kInvalidSeed: return "invalid seed";
    case IkStatus::kSeedOutsideLimits: return "seed outside joint limits";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kOutsideJointLimits: return "outside joint limits";
    case IkStatus::kMaxIterations: return "max iterations";
    case IkStatus::kTimeout: return "timeout";
    case IkStatus::kRejected: return "rejected";
  }
  return "?";
}

}  // namespace tracepick::motion
