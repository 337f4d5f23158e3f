#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/faults/camera_fault_injector.h"
#include "tracepick/systems/pick/grasp_planner.h"
#include "tracepick/systems/pick/pick_sequencer.h"
#include "tracepick/systems/tracepen/operator_model.h"

namespace tracepick::diagrams {

/// Which proposer the pick diagram runs (issue #8's baselines).
enum class ProposerPolicy {
  kFcn,       ///< the thesis's networks (shipped models by default)
  kPen,       ///< exactly where the operator touched, no perception
  kAnalytic,  ///< a geometric heuristic on the depth image
};
const char* to_string(ProposerPolicy policy);
/// "fcn", "pen", "analytic"; std::invalid_argument naming the text otherwise.
ProposerPolicy ParseProposerPolicy(const std::string& text);

/// Faults injected on purpose (probabilities per capture, touch or trial).
struct FaultConfig {
  faults::CameraFaultConfig camera;     ///< dropped frames, depth holes (per capture)
  double pen_dropout_probability{0.0};  ///< tracking lost at a touch (per touch)
  double vacuum_leak_probability{0.0};  ///< per trial: the vacuum leaks ...
  double vacuum_leak_factor{0.3};       ///< ... and keeps this share of its holding force
};

/// Everything `tracepick simulate` varies: the embedded default is the thesis scenario (five
/// thesis parts in a bin, shipped models, simulated operator). Loaded from YAML/JSON by
/// LoadPickSimulationConfig; every field has a default.
struct PickSimulationConfig {
  ProposerPolicy policy{ProposerPolicy::kFcn};
  /// Model files (absolute, or relative to the models directory); "" = none.
  std::string suction_model{"fcn/suction.pt"};
  std::string grasp_model{"fcn/grasp.pt"};
  /// Inference precision (fp32 | bf16 | auto, perception/fcn/fcn_precision.h). float32 by
  /// default: the reference the shipped models were evaluated in (a seed replays bit for bit on
  /// one machine either way; oneDNN's kernels differ between instruction sets).
  std::string model_precision{"fp32"};
  /// Both networks at once on two one-thread workers (FcnPredictorConfig::parallel_networks):
  /// for one cell in real time (`tracepick run`); Monte-Carlo runs already use every core.
  bool parallel_networks{false};
  /// Scene: parts dropped into the bin, drawn from `mix` (empty: the whole catalogue). Trial i
  /// settles its own bin, scene i (scene_pool 0), or trials cycle through `scene_pool` bins
  /// settled once (scene j seeded from the run seed and j): faster, but trials in one bin are
  /// not independent, so per-part rates then describe only the few parts those bins hold.
  int parts_per_bin{6};
  std::vector<std::string> mix;
  int scene_pool{0};
  bool depth_noise{true};  ///< RealSense depth noise on the captures
  std::string joint_limits{"ur10_default"};  ///< a motion::JointLimits::Named set
  /// The planner keeps the robot this far (m) from the bin's walls and rim: its collision model
  /// is exact, the physics engine's contacts start a little before touching (collision margins),
  /// and a real controller's path deviates by millimetres. The floor is not padded (the pad
  /// meets parts lying on it).
  double obstacle_padding{0.01};
  /// planner.min_pad_holding_force NaN (the default; YAML `min_pad_force_n: auto`) = the
  /// heaviest catalogue part's weight x kPadForceSafety: a vacuum gripper cannot weigh a part
  /// before it lifts it, and a pad that cannot carry every part drops some in the transfer (the
  /// 6 mm pad, 2.3 N, carried no 200 g motor in 1000 trials). floor_z NaN = the bin's floor.
  pick::GraspPlannerConfig planner{[] {
    pick::GraspPlannerConfig c;
    c.min_pad_holding_force = std::numeric_limits<double>::quiet_NaN();
    return c;
  }()};
  static constexpr double kPadForceSafety = 1.5;  ///< the lift's acceleration, and some peel moment
  /// m: 1.4x the pixels of the 0.45 m view and half its depth noise; a neighbour up to 40 mm
  /// taller than the touched surface stays beyond the D435's 0.28 m minimum range.
  static constexpr double kCloseViewHeight = 0.32;
  /// ready_q is computed (camera above the bin). touch_ahead defaults to true here: the operator
  /// touches the next part while the robot carries the last one away, so every trial starts
  /// where such a cycle asks for its touch (PickSimulation: the arm over the bin, the previous
  /// part still to place) and its time ends when its own part clears the bin. A cycle whose first
  /// look gives nothing to pick looks again from kCloseViewHeight (YAML poses.close_view_height).
  pick::PickSequencerConfig sequencer{[] {
    pick::PickSequencerConfig c;
    c.touch_ahead = true;
    c.close_view_height = kCloseViewHeight;
    return c;
  }()};
  /// The simulated operator. Its target defaults to kRandomFree ("free": any part a person
  /// can touch, so the trials cover every part a bin offers), not OperatorConfig's kTopmost.
  /// sweet_spot_P NaN (the default; YAML `sweet_spot: auto`) = the centre of the bin's floor: the
  /// lighthouse stations are set up around the work area, so the tracker is best there (its
  /// error grows with the distance from that point, OperatorConfig::tracker_sigma_per_m).
  tracepen::OperatorConfig pen_operator{[] {
    tracepen::OperatorConfig c;
    c.policy = tracepen::TargetPolicy::kRandomFree;
    c.sweet_spot_P = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    return c;
  }()};
  bool SweetSpotIsAuto() const { return pen_operator.sweet_spot_P.array().isNaN().any(); }
  FaultConfig faults;
  double trial_timeout{60.0};     ///< s of simulated time per trial
  double place_tolerance{0.15};   ///< m: a part this close (in x, y) to the place point was placed
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// Reads a YAML (or JSON) file over the defaults. Throws std::invalid_argument naming the file,
/// the key and the problem: an unknown key, a wrong type, a value out of range, no such file.
PickSimulationConfig LoadPickSimulationConfig(const std::string& path);
/// The same from text (`source` names it in errors).
PickSimulationConfig ParsePickSimulationConfig(const std::string& text, const std::string& source);

}  // namespace tracepick::diagrams
