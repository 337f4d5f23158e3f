#include "tracepick/systems/pick/ik_block.h"

#include <stdexcept>

namespace tracepick::pick {

using systems::Context;

IkBlock::IkBlock(motion::UrKinematics kinematics, const Eigen::Isometry3d& X_ET, motion::JointLimits limits,
                 Filter filter)
    : kinematics_(std::move(kinematics)), X_ET_(X_ET), limits_(std::move(limits)), filter_(std::move(filter)) {
  if (limits_.size() != 6) {
    throw std::logic_error("IkBlock: the joint limits '" + limits_.name() + "' have " +
                           std::to_string(limits_.size()) + " joints; a UR arm has 6");
  }
  if (!X_ET_.matrix().allFinite()) throw std::logic_error("IkBlock: the tool offset X_ET is not finite");
  DeclareAbstractInputPort("X_RT", Eigen::Isometry3d::Identity());
  DeclareVectorInputPort("q_seed", 6);
  answer_cache_ = DeclareCacheEntry<IkAnswer>(
      "ik answer", IkAnswer{}, [this](const Context& c, IkAnswer* answer) { CalcAnswer(c, answer); },
      {all_input_ports_ticket()});
  DeclareAbstractOutputPort<IkAnswer>(
      "answer", IkAnswer{}, [this](const Context& c, IkAnswer* answer) { *answer = EvalCacheEntry<IkAnswer>(c, answer_cache_); },
      {cache_entry_ticket(answer_cache_)});
  DeclareVectorOutputPort("q", 6, &IkBlock::CalcQ, {cache_entry_ticket(answer_cache_)});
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
  const motion::UrIkResult result = kinematics_.SolveTool(X_RT, X_ET_, answer->q, limits_);
  answer->num_solutions = result.size();
  if (result.empty()) {
    answer->reason = result.reason();
    return;
  }
  for (const motion::UrIkSolution& solution : result) {
    if (filter_ && !filter_(solution.q)) {
      ++answer->num_rejected;
      continue;
    }
    answer->ok = true;
    answer->q = solution.q;
    answer->reason = "solved";
    return;
  }
  answer->reason = "all " + std::to_string(result.size()) + " solutions were rejected by the validity filter";
}

void IkBlock::CalcQ(const Context& context, Eigen::VectorXd* q) const {
  *q = EvalCacheEntry<IkAnswer>(context, answer_cache_).q;
}

}  // namespace tracepick::pick
