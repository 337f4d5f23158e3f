#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/pick/pick_outcome.h"

namespace tracepick::diagrams {

/// What one simulated pick trial produced: one line of `tracepick simulate`'s trials.jsonl.
/// Points are in the robot base frame R (m); pixels in the capture's depth image (u right, v down).
struct PickTrialRecord {
  std::int64_t trial{0};
  std::uint64_t seed{0};       ///< DeriveSeed(base seed, trial): replays the trial alone
  std::string policy;          ///< "fcn", "pen" or "analytic"
  std::string part;            ///< catalogue type of the part the operator touched ("" if none)
  std::int32_t part_id{0};     ///< its id in the scene (0: none)
  std::int32_t picked_part_id{0};  ///< the part that ended up on the gripper (0: none)
  /// "suction_L", "suction_M", "suction_S", "jaw", or "none" when no grasp was attempted.
  std::string gripper{"none"};
  bool success{false};
  std::string cause{"ok"};     ///< "ok" on success, else a failure cause (PickCause names)
  std::string message;         ///< a sentence on what happened (why it failed)
  double cycle_time_s{0.0};    ///< simulated time from the touch request to the end of the cycle
  int attempts{0};             ///< grasp attempts (re-approaches included)
  double quality{0.0};         ///< the predicted quality of the chosen candidate
  std::optional<Eigen::Vector3d> pen_point_R;        ///< where the operator touched (truth)
  std::optional<Eigen::Vector3d> predicted_point_R;  ///< the planned TCP target
  std::optional<Eigen::Vector3d> true_point_R;       ///< where the TCP was when the grip closed
  std::optional<Eigen::Vector2d> pen_pixel;          ///< the pen point in the capture
  std::optional<Eigen::Vector2d> predicted_pixel;    ///< the chosen candidate's pixel
  /// Time spent in each phase of the cycle, in order (phase name, s).
  std::vector<std::pair<std::string, double>> phases;
  /// Relative path (from the output folder) of the trial's annotated depth image, "" if none.
  std::string image;
};

/// Copies what the sequencer's outcome says into `record`, for any plant: cycle time (to `now`
/// while the cycle runs), attempts, phases (the running one included), the chosen plan's gripper,
/// quality, point and pixel, the pen pixel and the grip point. Success, cause, the parts and
/// the pen point are the caller's (a simulation judges them from the ground truth).
void CopyOutcome(const pick::PickOutcome& outcome, double now, PickTrialRecord* record);

}  // namespace tracepick::diagrams
