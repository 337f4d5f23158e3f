#include "tracepick/diagrams/pick_trial_record.h"

namespace tracepick::diagrams {

void CopyOutcome(const pick::PickOutcome& outcome, double now, PickTrialRecord* record) {
  PickTrialRecord& r = *record;
  // From the touch request to the next one (PickOutcome::cycle_time), or to now when cut off.
  r.cycle_time_s = outcome.done ? outcome.cycle_time()
                                : (outcome.next_touch_time ? *outcome.next_touch_time : now) - outcome.start_time;
  r.attempts = outcome.attempts;
  r.phases = outcome.phases;
  if (!outcome.done) r.phases.emplace_back(pick::PickPhaseName(outcome.phase), now - outcome.start_time);
  if (outcome.plan) {
    r.gripper = outcome.plan->GripperName();
    r.quality = outcome.plan->quality;
    r.predicted_point_R = outcome.plan->p_RS;
    r.predicted_pixel = Eigen::Vector2d(outcome.plan->u, outcome.plan->v);
  }
  r.pen_pixel = outcome.pen_pixel;
  r.true_point_R = outcome.grip_point_R;
}

}  // namespace tracepick::diagrams
