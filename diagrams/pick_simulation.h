#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tracepick/common/triangle_mesh.h"
#include "tracepick/diagrams/pick_diagram.h"
#include "tracepick/diagrams/pick_simulation_config.h"
#include "tracepick/diagrams/pick_trial_record.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/systems/analysis/monte_carlo.h"

namespace tracepick::perception {
class FcnPredictor;
}

namespace tracepick::diagrams {

/// What a trial leaves besides its record, for reports (the capture and the plan tried).
struct PickTrialArtifacts {
  std::shared_ptr<const plants::CameraFrame> capture;
  std::optional<pick::GraspPlan> plan;
  /// When set before the trial: one CSV line per control step (TraceHeader() names the columns):
  /// the phase, the TCPs, the gripper sensors and the touched part's pose, for debugging a trial.
  std::optional<std::vector<std::string>> trace;
  static std::string TraceHeader();
};

/// The Monte-Carlo harness of `tracepick simulate`: the pick diagram (BuildPickDiagram) on the
/// Bullet plant with a simulated operator, one trial per seed.
///
/// Trial i runs scene i (scene_pool 0) or scene (i mod scene_pool) — a bin of parts_per_bin
/// parts settled from seed DeriveSeed(base_seed, scene index) — with the operator, depth noise
/// and faults drawn from the trial's seed, so a trial is a pure function of (base seed, i): the
/// same on any thread count, alone (--trial I) or in a run. The outcome comes from the sequencer;
/// the ground truth then decides: the touched part must lie at the place point (else wrong_part /
/// not_placed).
///
/// Thread-safe: RunTrial is const; pooled scenes are settled once on first use and shared; the
/// motion planner and the FCN predictor are shared by every trial.
class PickSimulation {
 public:
  /// Loads the models and builds the cell. Throws std::runtime_error / std::invalid_argument for
  /// a bad config, catalogue entry or model file, naming it — before any trial runs.
  PickSimulation(PickSimulationConfig config, parts::PartCatalogue catalogue, std::uint64_t base_seed);
  ~PickSimulation();

  const PickSimulationConfig& config() const { return config_; }
  std::uint64_t base_seed() const { return base_seed_; }
  const bullet::CellConfig& cell() const { return cell_; }

  /// Runs trial `info.index` (seed info.seed). Never throws for a failed pick: physics failures
  /// and exceptions inside the simulation become the cause "simulation_error".
  PickTrialRecord RunTrial(const systems::TrialInfo& info, PickTrialArtifacts* artifacts = nullptr) const;
  /// The pick diagram of scene 0 as Graphviz DOT.
  std::string DiagramDot() const;
  /// The settled scene trial `index` uses: scene `index` mod scene_pool, settled once and kept,
  /// or with scene_pool 0 scene `index`, settled for this call (the same scene a pool larger than
  /// `index` holds).
  std::shared_ptr<const bullet::Scene> SceneForTrial(std::int64_t index) const;

 private:
  PickDiagram BuildTrialDiagram(const bullet::Scene& scene, std::uint64_t seed, bool vacuum_leak) const;
  std::unique_ptr<systems::System> MakeProposer() const;

  PickSimulationConfig config_;
  parts::PartCatalogue catalogue_;
  std::uint64_t base_seed_;
  bullet::CellConfig cell_;
  PickDiagramSetup setup_;
  std::map<std::string, TriangleMesh> meshes_;
  std::shared_ptr<const perception::FcnPredictor> predictor_;
  struct ScenePool;
  std::unique_ptr<ScenePool> pool_;
};

}  // namespace tracepick::diagrams
