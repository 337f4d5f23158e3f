#include "tracepick/systems/pick/numeric_ik_block.h"

#include <utility>

namespace tracepick::pick {

using systems::Context;

NumericIkBlock::NumericIkBlock(motion::NumericIkSolver solver, Filter filter)
    : solver_(std::move(solver)), filter_(std::move(filter)) {
  const int n = solver_.num_joints();
  DeclareAbstractInputPort("X_RF", Eigen::Isometry3d::Identity());
  DeclareVectorInputPort("q_seed", n);
  // The answer port caches the solve; q reads it, so the IK runs once per input change.
  const auto& answer = static_cast<const systems::LeafOutputPort&>(
      DeclareAbstractOutputPort("answer", &NumericIkBlock::CalcAnswer, {all_input_ports_ticket()}));
  DeclareVectorOutputPort("q", n, &NumericIkBlock::CalcQ, {cache_entry_ticket(answer.cache_entry().index())});
}

void NumericIkBlock::CalcAnswer(const Context& context, motion::NumericIkResult* answer) const {
  const auto& X_RF = get_input_port(0).Eval<Eigen::Isometry3d>(context);
  const Eigen::VectorXd& seed = get_input_port(1).Eval(context);
  // NaN targets and seeds are statuses of the solver (its q is then finite and in limits).
  *answer = solver_.Solve(X_RF, seed);
  if (answer->ok() && filter_ && !filter_(answer->q)) {
    answer->status = motion::IkStatus::kRejected;
    answer->reason = "the solution was rejected by the validity filter";
  }
}

void NumericIkBlock::CalcQ(const Context& context, Eigen::VectorXd* q) const {
  const auto& answer = get_output_port(0).Eval<motion::NumericIkResult>(context);
  if (answer.ok()) {
    *q = answer.q;
    return;
  }
  const Eigen::VectorXd& seed = get_input_port(1).Eval(context);
  // Hold the seed when it is usable; otherwise the solver's in-limit fallback (never NaN).
  *q = seed.allFinite() && solver_.limits().Contains(seed) ? seed : answer.q;
}

}  // namespace tracepick::pick
