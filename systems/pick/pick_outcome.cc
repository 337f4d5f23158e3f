#include "tracepick/systems/pick/pick_outcome.h"

namespace tracepick::pick {

const char* PickCauseName(PickCause cause) {
  switch (cause) {
    case PickCause::kOk: return "ok";
    case PickCause::kPenTimeout: return "pen_timeout";
    case PickCause::kPenTrackingLost: return "pen_tracking_lost";
    case PickCause::kPenOutOfView: return "pen_out_of_view";
    case PickCause::kViewUnreachable: return "view_unreachable";
    case PickCause::kCameraFrameDropped: return "camera_frame_dropped";
    case PickCause::kNoCandidate: return "no_candidate";
    case PickCause::kNoReachableGrasp: return "no_reachable_grasp";
    case PickCause::kNoSeal: return "no_seal";
    case PickCause::kJawMissed: return "jaw_missed";
    case PickCause::kDroppedInLift: return "dropped_in_lift";
    case PickCause::kDroppedInTransfer: return "dropped_in_transfer";
    case PickCause::kPlaceUnreachable: return "place_unreachable";
    case PickCause::kMotionRejected: return "motion_rejected";
    case PickCause::kTimeout: return "timeout";
    case PickCause::kWrongPart: return "wrong_part";
    case PickCause::kNotPlaced: return "not_placed";
    case PickCause::kSimulationError: return "simulation_error";
  }
  return "unknown";
}

std::vector<PickCause> AllPickCauses() {
  std::vector<PickCause> all;
  for (int i = 0; i <= static_cast<int>(PickCause::kSimulationError); ++i) all.push_back(static_cast<PickCause>(i));
  return all;
}

const char* PickPhaseName(PickPhase phase) {
  switch (phase) {
    case PickPhase::kStart: return "start";
    case PickPhase::kFinishPrevious: return "finish_previous";
    case PickPhase::kWaitTouch: return "wait_touch";
    case PickPhase::kMoveToView: return "move_to_view";
    case PickPhase::kSettle: return "settle";
    case PickPhase::kCapture: return "capture";
    case PickPhase::kMoveToPreGrasp: return "move_to_pre_grasp";
    case PickPhase::kApproach: return "approach";
    case PickPhase::kGrip: return "grip";
    case PickPhase::kRetreat: return "retreat";
    case PickPhase::kLift: return "lift";
    case PickPhase::kTransfer: return "transfer";
    case PickPhase::kRelease: return "release";
    case PickPhase::kDone: return "done";
  }
  return "unknown";
}

}  // namespace tracepick::pick
