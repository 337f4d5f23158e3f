#include "tracepick/diagrams/pick_simulation_config.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::diagrams {
namespace {

TEST(PickSimulationConfigTest, EmptyTextIsTheDefaultScenario) {
  const PickSimulationConfig c = ParsePickSimulationConfig("", "empty.yaml");
  EXPECT_EQ(c.policy, ProposerPolicy::kFcn);
  EXPECT_EQ(c.suction_model, "fcn/suction.pt");
  EXPECT_EQ(c.model_precision, "fp32");
  EXPECT_FALSE(c.parallel_networks);
  EXPECT_EQ(c.planner.gripper, pick::GripperPolicy::kBestQuality);
  EXPECT_TRUE(std::isnan(c.planner.min_pad_holding_force));  // auto: from the catalogue
}

TEST(PickSimulationConfigTest, TheWeakestPadIsAutoOrANumber) {
  EXPECT_DOUBLE_EQ(ParsePickSimulationConfig("gripper: {min_pad_force_n: 4}\n", "a.yaml").planner.min_pad_holding_force, 4.0);
  EXPECT_DOUBLE_EQ(ParsePickSimulationConfig("gripper: {min_pad_force_n: 0}\n", "a.yaml").planner.min_pad_holding_force, 0.0);
  EXPECT_TRUE(std::isnan(ParsePickSimulationConfig("gripper: {min_pad_force_n: auto}\n", "a.yaml").planner.min_pad_holding_force));
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig("gripper: {min_pad_force_n: -1}\n", "a.yaml"), std::invalid_argument,
                                  "min_pad_holding_force must be >= 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig("gripper: {min_pad_force_n: strong}\n", "a.yaml"),
                                  std::invalid_argument, "gripper.min_pad_force_n");
}

TEST(PickSimulationConfigTest, TheCloseLookIsOnByDefaultAndBelowTheView) {
  EXPECT_DOUBLE_EQ(ParsePickSimulationConfig("", "a.yaml").sequencer.close_view_height,
                   PickSimulationConfig::kCloseViewHeight);
  EXPECT_DOUBLE_EQ(ParsePickSimulationConfig("poses: {close_view_height: 0.3}\n", "a.yaml").sequencer.close_view_height, 0.3);
  EXPECT_DOUBLE_EQ(ParsePickSimulationConfig("poses: {close_view_height: 0}\n", "a.yaml").sequencer.close_view_height, 0.0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig("poses: {view_height: 0.3}\n", "a.yaml"), std::invalid_argument,
                                  "close_view_height 0.320000 must be below view_height 0.300000");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig("poses: {close_view_height: near}\n", "a.yaml"),
                                  std::invalid_argument, "poses.close_view_height");
}

TEST(PickSimulationConfigTest, TheTrackersSweetSpotIsAutoOrAPoint) {
  EXPECT_TRUE(PickSimulationConfig{}.SweetSpotIsAuto());
  EXPECT_TRUE(ParsePickSimulationConfig("operator: {sweet_spot: auto}\n", "a.yaml").SweetSpotIsAuto());
  const PickSimulationConfig placed = ParsePickSimulationConfig("operator: {sweet_spot: [0.7, 0.1, 0.02]}\n", "a.yaml");
  EXPECT_FALSE(placed.SweetSpotIsAuto());
  EXPECT_EQ(placed.pen_operator.sweet_spot_P, Eigen::Vector3d(0.7, 0.1, 0.02));
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig("operator: {sweet_spot: [0.7, 0.1]}\n", "a.yaml"),
                                  std::invalid_argument, "operator.sweet_spot");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig("operator: {sweet_spot: centre}\n", "a.yaml"),
                                  std::invalid_argument, "operator.sweet_spot");
}

TEST(PickSimulationConfigTest, ReadsEverySection) {
  const PickSimulationConfig c = ParsePickSimulationConfig(
      "policy: analytic\n"
      "models: {suction: a.pt, grasp: b.pt, precision: bf16, parallel: true}\n"
      "scene: {parts_per_bin: 3, pool: 2, mix: [housing], depth_noise: false}\n"
      "gripper: {policy: jaw-only, pad: S, jaw_force_n: 7}\n"
      "poses: {view_height: 0.4, place: [0.2, 0.5, 0.1]}\n"
      "motion: {joint_limits: thesis_table_4_1, transfer_speed: 0.8}\n"
      "sequencer: {max_attempts: 2, recapture_after_drop: false}\n"
      "operator: {target: random, placement_sigma_m: 0.002}\n"
      "faults: {camera_drop: 0.1, pen_dropout: 0.2, vacuum_leak: 0.05}\n"
      "trial: {timeout_s: 20}\n",
      "full.yaml");
  EXPECT_EQ(c.policy, ProposerPolicy::kAnalytic);
  EXPECT_EQ(c.grasp_model, "b.pt");
  EXPECT_EQ(c.model_precision, "bf16");
  EXPECT_TRUE(c.parallel_networks);
  EXPECT_EQ(c.parts_per_bin, 3);
  EXPECT_EQ(c.scene_pool, 2);
  EXPECT_EQ(c.mix, std::vector<std::string>{"housing"});
  EXPECT_FALSE(c.depth_noise);
  EXPECT_EQ(c.planner.gripper, pick::GripperPolicy::kJawOnly);
  EXPECT_EQ(c.planner.pad, pick::PadPolicy::kSmall);
  EXPECT_EQ(c.sequencer.jaw_force_n, 7);
  EXPECT_DOUBLE_EQ(c.sequencer.view_height, 0.4);
  EXPECT_TRUE(c.sequencer.place_point_R.isApprox(Eigen::Vector3d(0.2, 0.5, 0.1)));
  EXPECT_EQ(c.joint_limits, "thesis_table_4_1");
  EXPECT_DOUBLE_EQ(c.sequencer.transfer_speed, 0.8);
  EXPECT_EQ(c.sequencer.max_attempts, 2);
  EXPECT_FALSE(c.sequencer.recapture_after_drop);
  EXPECT_EQ(c.pen_operator.policy, tracepen::TargetPolicy::kRandom);
  EXPECT_DOUBLE_EQ(c.faults.camera.drop_probability, 0.1);
  EXPECT_DOUBLE_EQ(c.faults.pen_dropout_probability, 0.2);
  EXPECT_DOUBLE_EQ(c.faults.vacuum_leak_probability, 0.05);
  EXPECT_DOUBLE_EQ(c.trial_timeout, 20.0);
}

TEST(PickSimulationConfigTest, BadInputNamesFileKeyAndProblem) {
  const std::pair<const char*, const char*> cases[] = {
      {"sceen: {}\n", "sceen: unknown key"},
      {"scene: {parts_per_bin: many}\n", "scene.parts_per_bin: cannot read 'many' as an integer"},
      {"policy: magic\n", "unknown policy 'magic'"},
      {"models: {precision: half}\n", "models.precision: FCN precision 'half'"},
      {"models: {parallel: 2}\n", "models.parallel"},
      {"gripper: {policy: both}\n", "unknown gripper policy 'both'"},
      {"poses: {place: [1, 2]}\n", "poses.place: expected 3 numbers, got 2"},
      {"faults: {camera_drop: 2}\n", "drop_probability must be in [0, 1]"},
      {"scene: {pool: -1}\n", "scene.pool must be >= 0"},
      {"motion: {joint_limits: nope}\n", "nope"},
      {"sequencer: {max_attempts: 0}\n", "max_attempts"},
      {"operator: {target: nearest}\n", "unknown target 'nearest'"},
      {"[1, 2\n", "not valid YAML"},
  };
  for (const auto& [text, message] : cases) {
    SCOPED_TRACE(text);
    TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig(text, "bad.yaml"), std::invalid_argument, message);
    TRACEPICK_EXPECT_THROWS_MESSAGE(ParsePickSimulationConfig(text, "bad.yaml"), std::invalid_argument, "bad.yaml");
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadPickSimulationConfig("/nonexistent/sim.yaml"), std::invalid_argument,
                                  "/nonexistent/sim.yaml: cannot open");
}

}  // namespace
}  // namespace tracepick::diagrams
