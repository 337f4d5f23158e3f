#include "tracepick/diagrams/pick_simulation_config.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "tracepick/common/strict_yaml_reader.h"
#include "tracepick/perception/fcn/fcn_precision.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"

namespace tracepick::diagrams {
namespace {

using Reader = StrictYamlReader;

void RequireProbability(const char* field, double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument(std::string("faults.") + field + " must be in [0, 1], got " + std::to_string(p));
  }
}

}  // namespace

const char* to_string(ProposerPolicy policy) {
  switch (policy) {
    case ProposerPolicy::kFcn: return "fcn";
    case ProposerPolicy::kPen: return "pen";
    case ProposerPolicy::kAnalytic: return "analytic";
  }
  return "?";
}

ProposerPolicy ParseProposerPolicy(const std::string& text) {
  if (text == "fcn") return ProposerPolicy::kFcn;
  if (text == "pen") return ProposerPolicy::kPen;
  if (text == "analytic") return ProposerPolicy::kAnalytic;
  throw std::invalid_argument("unknown policy '" + text + "' (choose fcn, pen or analytic)");
}

void PickSimulationConfig::Validate() const {
  if (policy == ProposerPolicy::kFcn && suction_model.empty() && grasp_model.empty()) {
    throw std::invalid_argument("models: policy fcn needs a suction or a grasp model");
  }
  try {
    perception::ParseFcnPrecision(model_precision);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("models.precision: ") + e.what());
  }
  if (parts_per_bin < 1) throw std::invalid_argument("scene.parts_per_bin must be >= 1, got " + std::to_string(parts_per_bin));
  if (scene_pool < 0) {
    throw std::invalid_argument("scene.pool must be >= 0 (0 = a new scene per trial), got " + std::to_string(scene_pool));
  }
  motion::JointLimits::Named(joint_limits);  // throws for an unknown set
  if (!(obstacle_padding >= 0.0 && obstacle_padding <= 0.05)) {
    throw std::invalid_argument("motion.obstacle_padding must be in [0, 0.05] m, got " + std::to_string(obstacle_padding));
  }
  pick::GraspPlannerConfig planner_check = planner;
  if (std::isnan(planner_check.min_pad_holding_force)) planner_check.min_pad_holding_force = 0.0;  // auto
  planner_check.Validate();
  pick::PickSequencerConfig sequencer_check = sequencer;
  sequencer_check.Validate();
  tracepen::OperatorConfig operator_check = pen_operator;
  if (SweetSpotIsAuto()) operator_check.sweet_spot_P.setZero();
  operator_check.Validate();
  faults.camera.Validate();
  RequireProbability("pen_dropout", faults.pen_dropout_probability);
  RequireProbability("vacuum_leak", faults.vacuum_leak_probability);
  RequireProbability("vacuum_leak_factor", faults.vacuum_leak_factor);
  if (!(trial_timeout > 0.0)) throw std::invalid_argument("trial.timeout_s must be > 0");
  if (!(place_tolerance > 0.0)) throw std::invalid_argument("poses.place_tolerance must be > 0");
}

PickSimulationConfig ParsePickSimulationConfig(const std::string& text, const std::string& source) {
  Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    r.Fail("(file)", std::string("not valid YAML: ") + e.what());
  }
  PickSimulationConfig c;
  if (!root || root.IsNull()) return c;
  r.Keys(root, "", {"policy", "models", "scene", "gripper", "poses", "motion", "sequencer", "operator", "faults", "trial"});
  std::string text_value;
  if (root["policy"]) {
    r.Get(root, "policy", "", &text_value);
    try {
      c.policy = ParseProposerPolicy(text_value);
    } catch (const std::invalid_argument& e) {
      r.Fail("policy", e.what());
    }
  }
  const YAML::Node models = root["models"];
  r.Keys(models, "models", {"suction", "grasp", "precision", "parallel"});
  r.Get(models, "suction", "models", &c.suction_model);
  r.Get(models, "grasp", "models", &c.grasp_model);
  r.Get(models, "precision", "models", &c.model_precision);
  r.Get(models, "parallel", "models", &c.parallel_networks);

  const YAML::Node scene = root["scene"];
  r.Keys(scene, "scene", {"parts_per_bin", "mix", "pool", "depth_noise"});
  r.Get(scene, "parts_per_bin", "scene", &c.parts_per_bin);
  r.Get(scene, "mix", "scene", &c.mix);
  r.Get(scene, "pool", "scene", &c.scene_pool);
  r.Get(scene, "depth_noise", "scene", &c.depth_noise);

  const YAML::Node gripper = root["gripper"];
  r.Keys(gripper, "gripper", {"policy", "pad", "jaw_quality_weight", "suction_press", "pad_flatness_rms", "jaw_force_n",
                              "min_pad_force_n", "max_roi_distance", "max_roi_surface_distance"});
  if (gripper && gripper["policy"]) {
    r.Get(gripper, "policy", "gripper", &text_value);
    try {
      c.planner.gripper = pick::ParseGripperPolicy(text_value);
    } catch (const std::invalid_argument& e) {
      r.Fail("gripper.policy", e.what());
    }
  }
  if (gripper && gripper["pad"]) {
    r.Get(gripper, "pad", "gripper", &text_value);
    try {
      c.planner.pad = pick::ParsePadPolicy(text_value);
    } catch (const std::invalid_argument& e) {
      r.Fail("gripper.pad", e.what());
    }
  }
  r.Get(gripper, "jaw_quality_weight", "gripper", &c.planner.jaw_quality_weight);
  r.Get(gripper, "suction_press", "gripper", &c.planner.suction_press);
  r.Get(gripper, "pad_flatness_rms", "gripper", &c.planner.pad_flatness_rms);
  r.Get(gripper, "jaw_force_n", "gripper", &c.sequencer.jaw_force_n);
  if (gripper && gripper["min_pad_force_n"] && gripper["min_pad_force_n"].IsScalar() &&
      gripper["min_pad_force_n"].Scalar() == "auto") {
    c.planner.min_pad_holding_force = std::numeric_limits<double>::quiet_NaN();
  } else {
    r.Get(gripper, "min_pad_force_n", "gripper", &c.planner.min_pad_holding_force);
  }
  r.Get(gripper, "max_roi_distance", "gripper", &c.planner.max_roi_distance);
  r.Get(gripper, "max_roi_surface_distance", "gripper", &c.planner.max_roi_surface_distance);

  const YAML::Node poses = root["poses"];
  r.Keys(poses, "poses", {"view_height", "close_view_height", "lift_height", "pre_grasp_distance", "place", "place_tolerance"});
  r.Get(poses, "view_height", "poses", &c.sequencer.view_height);
  r.Get(poses, "close_view_height", "poses", &c.sequencer.close_view_height);
  r.Get(poses, "lift_height", "poses", &c.sequencer.lift_height);
  r.Get(poses, "pre_grasp_distance", "poses", &c.planner.pre_grasp_distance);
  r.GetVec3(poses, "place", "poses", &c.sequencer.place_point_R);
  r.Get(poses, "place_tolerance", "poses", &c.place_tolerance);

  const YAML::Node motion = root["motion"];
  r.Keys(motion, "motion",
         {"joint_limits", "obstacle_padding", "approach_speed", "lift_speed", "transfer_speed", "move_speed"});
  r.Get(motion, "joint_limits", "motion", &c.joint_limits);
  r.Get(motion, "obstacle_padding", "motion", &c.obstacle_padding);
  r.Get(motion, "approach_speed", "motion", &c.sequencer.approach_speed);
  r.Get(motion, "lift_speed", "motion", &c.sequencer.lift_speed);
  r.Get(motion, "transfer_speed", "motion", &c.sequencer.transfer_speed);
  r.Get(motion, "move_speed", "motion", &c.sequencer.move_speed);

  const YAML::Node seq = root["sequencer"];
  r.Keys(seq, "sequencer", {"max_attempts", "max_touches", "max_captures", "touch_timeout", "seal_timeout",
                            "jaw_close_timeout", "jaw_settle_time", "jaw_loss_time", "settle_time", "release_time",
                            "recapture_after_drop", "touch_ahead"});
  r.Get(seq, "max_attempts", "sequencer", &c.sequencer.max_attempts);
  r.Get(seq, "max_touches", "sequencer", &c.sequencer.max_touches);
  r.Get(seq, "max_captures", "sequencer", &c.sequencer.max_captures);
  r.Get(seq, "touch_timeout", "sequencer", &c.sequencer.touch_timeout);
  r.Get(seq, "seal_timeout", "sequencer", &c.sequencer.seal_timeout);
  r.Get(seq, "jaw_close_timeout", "sequencer", &c.sequencer.jaw_close_timeout);
  r.Get(seq, "jaw_settle_time", "sequencer", &c.sequencer.jaw_settle_time);
  r.Get(seq, "jaw_loss_time", "sequencer", &c.sequencer.jaw_loss_time);
  r.Get(seq, "settle_time", "sequencer", &c.sequencer.settle_time);
  r.Get(seq, "release_time", "sequencer", &c.sequencer.release_time);
  r.Get(seq, "recapture_after_drop", "sequencer", &c.sequencer.recapture_after_drop);
  r.Get(seq, "touch_ahead", "sequencer", &c.sequencer.touch_ahead);

  const YAML::Node op = root["operator"];
  r.Keys(op, "operator", {"target", "placement_sigma_m", "tracker_sigma_m", "tracker_sigma_per_m", "sweet_spot",
                          "reaction_time_s", "touch_time_s", "edge_margin_m"});
  if (op && op["target"]) {
    r.Get(op, "target", "operator", &text_value);
    if (text_value == "topmost") {
      c.pen_operator.policy = tracepen::TargetPolicy::kTopmost;
    } else if (text_value == "random") {
      c.pen_operator.policy = tracepen::TargetPolicy::kRandom;
    } else if (text_value == "free") {
      c.pen_operator.policy = tracepen::TargetPolicy::kRandomFree;
    } else {
      r.Fail("operator.target", "unknown target '" + text_value + "' (choose free, topmost or random)");
    }
  }
  r.Get(op, "placement_sigma_m", "operator", &c.pen_operator.placement_sigma_m);
  r.Get(op, "tracker_sigma_m", "operator", &c.pen_operator.tracker_sigma_m);
  r.Get(op, "tracker_sigma_per_m", "operator", &c.pen_operator.tracker_sigma_per_m);
  if (op && op["sweet_spot"] && op["sweet_spot"].IsScalar() && op["sweet_spot"].Scalar() == "auto") {
    c.pen_operator.sweet_spot_P = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  } else {
    r.GetVec3(op, "sweet_spot", "operator", &c.pen_operator.sweet_spot_P);
  }
  r.Get(op, "reaction_time_s", "operator", &c.pen_operator.reaction_time_s);
  r.Get(op, "touch_time_s", "operator", &c.pen_operator.touch_time_s);
  r.Get(op, "edge_margin_m", "operator", &c.pen_operator.edge_margin_m);

  const YAML::Node faults = root["faults"];
  r.Keys(faults, "faults", {"camera_drop", "depth_holes", "pen_dropout", "vacuum_leak", "vacuum_leak_factor"});
  r.Get(faults, "camera_drop", "faults", &c.faults.camera.drop_probability);
  r.Get(faults, "depth_holes", "faults", &c.faults.camera.holes_probability);
  r.Get(faults, "pen_dropout", "faults", &c.faults.pen_dropout_probability);
  r.Get(faults, "vacuum_leak", "faults", &c.faults.vacuum_leak_probability);
  r.Get(faults, "vacuum_leak_factor", "faults", &c.faults.vacuum_leak_factor);

  const YAML::Node trial = root["trial"];
  r.Keys(trial, "trial", {"timeout_s"});
  r.Get(trial, "timeout_s", "trial", &c.trial_timeout);
  try {
    c.Validate();
  } catch (const std::exception& e) {
    r.Fail("(values)", e.what());
  }
  return c;
}

PickSimulationConfig LoadPickSimulationConfig(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::invalid_argument(path + ": cannot open the config file");
  std::stringstream text;
  text << file.rdbuf();
  return ParsePickSimulationConfig(text.str(), path);
}

}  // namespace tracepick::diagrams
