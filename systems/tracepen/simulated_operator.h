#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/tracepen/operator_model.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::tracepen {

/// A simulated operator with a TracePen, for the Bullet plant:
///
///   cheat_part_poses (plants::PartPoses) ──▶ ┌───────────────────┐ ──▶ X_PT (Eigen::Isometry3d)
///   touch_request (std::int64_t, optional) ─▶ │ SimulatedOperator │ ──▶ touch (PenTouch)
///                                            │                   │ ──▶ tracking_valid (PenTracking)
///                                            └───────────────────┘ ──▶ cheat_touch (TouchSample)
///
/// When touch_request exceeds the last request handled (an open input counts as request 1: one
/// touch per episode), the operator starts: reaction_time_s + touch_time_s later (part of the
/// cycle time) it touches a point drawn by OperatorModel from the part poses at that moment and
/// the touch's sequence number increases. Updates run every `update_period` s (an unrestricted
/// update); all outputs read the state only, so the block breaks algebraic loops. Randomness
/// comes from the context (a RandomGenerator in abstract state, seeded with `default_seed` or by
/// SetRandomContext). A failed touch (no part, nothing facing up) makes tracking_valid false
/// with the reason and leaves the sequence unchanged.
class SimulatedOperator final : public systems::LeafSystem {
 public:
  struct State {
    RandomGenerator rng;
    std::int64_t handled_request{0};
    bool pending{false};
    double due_time{0.0};
    PenTouch touch;
    PenTracking tracking;
    Eigen::Isometry3d X_PT{Eigen::Isometry3d::Identity()};
    TouchSample last;
  };

  SimulatedOperator(OperatorConfig config, std::map<std::string, TriangleMesh> meshes, double update_period = 0.01,
                    std::uint64_t default_seed = RandomGenerator::kDefaultSeed);

  const OperatorModel& model() const { return model_; }

 private:
  void SetDefaultState(const systems::Context& context, systems::State* state) const override;
  void SetRandomState(const systems::Context& context, systems::State* state, RandomGenerator* generator) const override;
  void Update(const systems::Context& context, systems::State* next) const;
  void CalcXPT(const systems::Context& context, Eigen::Isometry3d* X_PT) const;
  void CalcTouch(const systems::Context& context, PenTouch* touch) const;
  void CalcTracking(const systems::Context& context, PenTracking* tracking) const;
  void CalcCheat(const systems::Context& context, TouchSample* sample) const;

  OperatorModel model_;
  std::uint64_t default_seed_;
};

}  // namespace tracepick::tracepen
