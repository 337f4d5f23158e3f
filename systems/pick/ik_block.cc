#include "tracepick/systems/pick/ik_block.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tracepick::pick {

using systems::Context;

IkBlock::IkBlock(motion::UrKinematics kinematics, const Eigen::Isometry3d& X_ET, motion::JointLimits limits,
                 Filter filter, int free_yaw_samples)
    : kinematics_(std::move(kinematics)),
      X_ET_(X_ET),
      limits_(std::move(limits)),
      filter_(std::move(filter)),
      free_yaw_samples_(free_yaw_samples) {
  if (free_yaw_samples_ < 0) {
    throw std::logic_error("IkBlock: free_yaw_samples must be >= 0, got " + std::to_string(free_yaw_samples_));
  }
  if (limits_.size() != 6) {
    throw std::logic_error("IkBlock: the joint limits '" + limits_.name() + "' have " +
                           std::to_string(limits_.size()) + " joints; a UR arm has 6");
  }
  if (!X_ET_.matrix().allFinite()) throw std::logic_error("IkBlock: the tool offset X_ET is not finite");
  DeclareAbstractInputPort("X_RT", Eigen::Isometry3d::Identity());
  DeclareVectorInputPort("q_seed", 6);
  // The answer port caches the solve; q reads it, so the IK runs once per input change.
  const auto& answer = static_cast<const systems::LeafOutputPort&>(
      DeclareAbstractOutputPort("answer", &IkBlock::CalcAnswer, {all_input_ports_ticket()}));
  DeclareVectorOutputPort("q", 6, &IkBlock::CalcQ, {cache_entry_ticket(answer.cache_entry().index())});
}

void IkBlock::CalcAnswer(const Context& context, IkAnswer* answer) const {
  const auto& X_RT = get_input_port(0).Eval<Eigen::Isometry3d>(context);
  const Eigen::VectorXd& seed = get_input_port(1).Eval(context);
  *answer = IkAnswer{};
  if (!seed.allFinite()) {
    answer->reason = "the seed is not finite";
    return;  // q stays zero: a NaN seed is never passed on
  }
  answer->q = seed;
  const motion::Vector6d seed6 = seed;
  // Each yaw gives its solutions sorted by distance to the seed; keep the nearest accepted one.
  const int num_yaws = std::max(1, free_yaw_samples_);
  double best_distance = std::numeric_limits<double>::infinity();
  std::string first_reason;
  for (int k = 0; k < num_yaws; ++k) {
    const Eigen::Isometry3d target =
        X_RT * Eigen::AngleAxisd(2.0 * M_PI * k / num_yaws, Eigen::Vector3d::UnitZ());
    const motion::UrIkResult result = kinematics_.SolveTool(target, X_ET_, seed6, limits_);
    if (result.empty() && first_reason.empty()) first_reason = result.reason();
    answer->num_solutions += result.size();
    for (const motion::UrIkSolution& solution : result) {
      if (solution.distance >= best_distance) break;  // sorted: nothing nearer in this yaw
      if (filter_ && !filter_(solution.q)) {
        ++answer->num_rejected;
        continue;
      }
      best_distance = solution.distance;
      answer->ok = true;
      answer->q = solution.q;
      break;
    }
  }
  if (answer->ok) {
    answer->reason = "solved";
  } else if (answer->num_solutions == 0) {
    answer->reason = first_reason;
  } else {
    answer->reason = "all " + std::to_string(answer->num_solutions) + " solutions were rejected by the validity filter";
  }
}

void IkBlock::CalcQ(const Context& context, Eigen::VectorXd* q) const {
  *q = get_output_port(0).Eval<IkAnswer>(context).q;
}

}  // namespace tracepick::pick
