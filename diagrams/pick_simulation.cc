#include "tracepick/diagrams/pick_simulation.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "tracepick/common/frames.h"
#include "tracepick/common/random_generator.h"
#include "tracepick/diagrams/pick_setup.h"
#include "tracepick/perception/fcn/fcn_predictor.h"
#include "tracepick/perception/fcn/fcn_predictor_block.h"
#include "tracepick/perception/proposers/analytic_grasp_proposer.h"
#include "tracepick/perception/proposers/pen_grasp_proposer.h"
#include "tracepick/plants/bullet/bullet_plant.h"
#include "tracepick/plants/bullet/suction_seal.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/tracepen/simulated_operator.h"

namespace tracepick::diagrams {
namespace {

std::string Csv(const Eigen::Vector3d& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%.5f,%.5f,%.5f", p.x(), p.y(), p.z());
  return buffer;
}

// One line of PickTrialArtifacts::trace.
std::string TraceLine(const PickDiagram& pick, const systems::Context& context, const pick::PickOutcome& outcome,
                      const parts::PartCatalogue& catalogue) {
  const systems::Context& plant = pick.diagram->GetSubsystemContext(*pick.plant, context);
  namespace names = plants::port_names;
  const auto& gripper = pick.plant->GetOutputPort(names::kGripperState).Eval<plants::GripperState>(plant);
  const auto& tcp_s = pick.plant->GetOutputPort(names::kXRTcpS).Eval<Eigen::Isometry3d>(plant);
  const auto& tcp = pick.plant->GetOutputPort(names::kXRTcp).Eval<Eigen::Isometry3d>(plant);
  const auto& parts = pick.plant->GetOutputPort(names::kCheatPartPoses).Eval<plants::PartPoses>(plant);
  const systems::Context& pen = pick.diagram->GetSubsystemContext(*pick.pen_source, context);
  const auto& touch = pick.pen_source->GetOutputPort("cheat_touch").Eval<tracepen::TouchSample>(pen);
  Eigen::Vector3d part = Eigen::Vector3d::Zero();
  std::string seal = "-";
  for (const auto& p : parts) {
    if (p.id != touch.part_id) continue;
    part = p.X_RP.translation();
    // Why the pad would (not) seal on the touched part right now (the plant's test).
    if (gripper.vacuum_on && !gripper.sealed) {
      const plants::SuctionSealResult r =
          plants::TestSuctionSeal(catalogue.Get(p.type).visual_mesh, p.X_RP, tcp_s, plants::PadDiameter(gripper.pad));
      seal = r.reason;
      for (char& c : seal) c = c == ',' ? ';' : c;
    }
  }
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), "%.3f,%s,", context.get_time(), pick::PickPhaseName(outcome.phase));
  std::string line = buffer;
  line += Csv(tcp_s.translation()) + "," + Csv(tcp.translation()) + ",";
  std::snprintf(buffer, sizeof(buffer), "%.4f,%.2f,%d,%d,%d,%.3f,%d,%d,", gripper.jaw_width_m, gripper.jaw_force_n,
                gripper.object_detected ? 1 : 0, gripper.vacuum_on ? 1 : 0, gripper.sealed ? 1 : 0,
                gripper.vacuum_level, gripper.attached_part_id, touch.part_id);
  return line + buffer + Csv(part) + "," + seal;
}

}  // namespace

std::string PickTrialArtifacts::TraceHeader() {
  return "t,phase,tcp_s_x,tcp_s_y,tcp_s_z,tcp_x,tcp_y,tcp_z,jaw_width,jaw_force,object_detected,vacuum_on,sealed,"
         "vacuum_level,attached_part,touched_part,part_x,part_y,part_z,seal";
}

struct PickSimulation::ScenePool {
  explicit ScenePool(int size) : flags(static_cast<size_t>(size)), scenes(static_cast<size_t>(size)) {}
  std::vector<std::once_flag> flags;
  std::vector<std::shared_ptr<const bullet::Scene>> scenes;
};

PickSimulation::PickSimulation(PickSimulationConfig config, parts::PartCatalogue catalogue, std::uint64_t base_seed)
    : config_(std::move(config)), catalogue_(std::move(catalogue)), base_seed_(base_seed) {
  config_.Validate();
  for (const std::string& name : config_.mix) catalogue_.Get(name);  // unknown names fail here, naming them
  if (catalogue_.size() == 0) throw std::invalid_argument("the part catalogue is empty");
  meshes_ = tracepen::MeshesFromCatalogue(catalogue_);

  const motion::RobotModel model = motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"));
  // Each trial starts where the previous cycle ended: the suction TCP at the place point (with
  // touch_ahead, below: where the previous cycle asked for this touch).
  motion::Vector6d place_q;
  setup_ = MakePickDiagramSetup(config_, model, cell_, catalogue_, config_.joint_limits, cell_.initial_q,
                                cell_.servo.control_period, &place_q);
  cell_.initial_q = place_q;
  setup_.X_RP = config_.pen_operator.X_RP;
  if (config_.SweetSpotIsAuto()) {
    config_.pen_operator.sweet_spot_P = config_.pen_operator.X_RP.inverse() * cell_.bin.X_RB.translation();
  }
  setup_.q_initial = place_q;
  if (setup_.sequencer.touch_ahead) {
    // Where a touch-ahead cycle asks for the next touch: its part lifted clear above the bin.
    Eigen::Vector3d over_bin = cell_.bin.X_RB.translation();
    over_bin.z() = setup_.sequencer.min_lift_z;
    const pick::FrameIk clear = setup_.motion->Solve("tcp_s", LookingDown(over_bin), place_q, true);
    if (!clear.ok) throw std::runtime_error("the lift's end above the bin is unreachable: " + clear.reason);
    cell_.initial_q = setup_.q_initial = clear.q;
    setup_.sequencer.begin_with_previous_transfer = true;
  }
  setup_.camera_faults = config_.faults.camera;
  setup_.pen_dropout_probability = config_.faults.pen_dropout_probability;
  predictor_ = MakeFcnPredictor(config_, setup_);
  pool_ = std::make_unique<ScenePool>(config_.scene_pool);
}

PickSimulation::~PickSimulation() = default;

std::shared_ptr<const bullet::Scene> PickSimulation::SceneForTrial(std::int64_t index) const {
  const auto settle = [&](std::int64_t j) {
    bullet::BinSceneOptions options;
    options.num_parts = config_.parts_per_bin;
    options.mix = config_.mix;
    options.seed = DeriveSeed(base_seed_ ^ 0x5CE9E5ull, static_cast<std::uint64_t>(j));
    return std::make_shared<const bullet::Scene>(bullet::GenerateBinScene(catalogue_, options, cell_));
  };
  // No pool: nothing is kept, so memory stays flat however many trials run.
  if (config_.scene_pool == 0) return settle(index);
  const auto j = static_cast<size_t>(index % config_.scene_pool);
  std::call_once(pool_->flags[j], [&] { pool_->scenes[j] = settle(static_cast<std::int64_t>(j)); });
  return pool_->scenes[j];
}

std::unique_ptr<systems::System> PickSimulation::MakeProposer() const {
  switch (config_.policy) {
    case ProposerPolicy::kFcn: return std::make_unique<perception::FcnPredictorBlock>(predictor_);
    case ProposerPolicy::kPen: return std::make_unique<perception::PenGraspProposer>();
    case ProposerPolicy::kAnalytic: return std::make_unique<perception::AnalyticGraspProposer>();
  }
  throw std::logic_error("unknown proposer policy");
}

PickDiagram PickSimulation::BuildTrialDiagram(const bullet::Scene& scene, std::uint64_t seed, bool vacuum_leak) const {
  bullet::CellConfig cell = cell_;
  if (vacuum_leak) cell.gripper.max_pressure_difference *= config_.faults.vacuum_leak_factor;
  bullet::SimCameraOptions camera;
  camera.intrinsics = setup_.intrinsics;
  camera.noise.enabled = config_.depth_noise;
  camera.noise_seed = DeriveSeed(seed, 1);
  camera.render.color = false;
  auto plant = std::make_unique<bullet::BulletPlant>(cell, scene, camera);
  auto pen = std::make_unique<tracepen::SimulatedOperator>(config_.pen_operator, meshes_);
  return BuildPickDiagram(setup_, std::move(plant), std::move(pen), MakeProposer());
}

std::string PickSimulation::DiagramDot() const {
  return BuildTrialDiagram(*SceneForTrial(0), base_seed_, false).diagram->GetGraphvizString();
}

PickTrialRecord PickSimulation::RunTrial(const systems::TrialInfo& info, PickTrialArtifacts* artifacts) const {
  PickTrialRecord record;
  record.trial = info.index;
  record.seed = info.seed;
  record.policy = to_string(config_.policy);
  RandomGenerator trial_rng(info.seed);
  const bool leak = trial_rng.Uniform() < config_.faults.vacuum_leak_probability;
  try {
    const std::shared_ptr<const bullet::Scene> scene = SceneForTrial(info.index);
    PickDiagram pick = BuildTrialDiagram(*scene, info.seed, leak);
    const systems::Diagram& diagram = *pick.diagram;
    std::unique_ptr<systems::Context> context = diagram.CreateDefaultContext();
    RandomGenerator generator(DeriveSeed(info.seed, 2));
    diagram.SetRandomContext(context.get(), &generator);
    systems::Simulator simulator(diagram, std::move(context));
    const auto& outcome_port = diagram.GetOutputPort("outcome");
    std::vector<std::string>* trace = artifacts && artifacts->trace ? &*artifacts->trace : nullptr;
    simulator.set_monitor([&](const systems::Context& c) {
      const auto& outcome = outcome_port.Eval<pick::PickOutcome>(c);
      if (trace) trace->push_back(TraceLine(pick, c, outcome, catalogue_));
      return outcome.done ? systems::EventStatus::ReachedTermination("cycle over") : systems::EventStatus::DidNothing();
    });
    simulator.AdvanceTo(config_.trial_timeout);
    const systems::Context& end = simulator.get_context();
    const auto& outcome = outcome_port.Eval<pick::PickOutcome>(end);

    // Ground truth: which part the operator touched, and which part lies at the place point.
    const systems::Context& pen_context = diagram.GetSubsystemContext(*pick.pen_source, end);
    const auto& touch = pick.pen_source->GetOutputPort("cheat_touch").Eval<tracepen::TouchSample>(pen_context);
    const systems::Context& plant_context = diagram.GetSubsystemContext(*pick.plant, end);
    const auto& parts =
        pick.plant->GetOutputPort(plants::port_names::kCheatPartPoses).Eval<plants::PartPoses>(plant_context);
    if (touch.ok) {
      record.part_id = touch.part_id;
      record.pen_point_R = touch.p_R_intended;
      for (const plants::PartPose& p : parts) {
        if (p.id == touch.part_id) record.part = p.type;
      }
    }
    std::int32_t placed = 0;
    const Eigen::Vector3d& place = config_.sequencer.place_point_R;
    for (const plants::PartPose& p : parts) {
      const Eigen::Vector3d x = p.X_RP.translation();
      if ((x.head<2>() - place.head<2>()).norm() < config_.place_tolerance && x.z() < place.z()) {
        if (placed == 0 || p.id == touch.part_id) placed = p.id;
      }
    }
    record.picked_part_id = placed != 0 ? placed : outcome.attached_part_id;
    CopyOutcome(outcome, end.get_time(), &record);
    if (!outcome.done) {
      record.success = false;
      record.cause = "timeout";
      record.message = "the cycle did not end within the trial timeout (" + std::to_string(config_.trial_timeout) +
                       " s), in phase " + pick::PickPhaseName(outcome.phase);
    } else if (!outcome.success) {
      record.success = false;
      record.cause = pick::PickCauseName(outcome.cause);
      record.message = outcome.message;
    } else if (placed != 0 && placed == touch.part_id) {
      record.success = true;
      record.cause = "ok";
      record.message = outcome.message;
    } else {
      record.success = false;
      record.cause = pick::PickCauseName(placed != 0 ? pick::PickCause::kWrongPart : pick::PickCause::kNotPlaced);
      record.message = placed != 0 ? "part " + std::to_string(placed) + " was placed, the operator touched part " +
                                         std::to_string(touch.part_id)
                                   : "the sequencer reported success, but no part lies at the place point";
    }
    if (artifacts) {
      if (outcome.plans) artifacts->capture = outcome.plans->frame;
      artifacts->plan = outcome.plan;
    }
  } catch (const std::exception& e) {
    record.success = false;
    record.cause = pick::PickCauseName(pick::PickCause::kSimulationError);
    record.message = e.what();
  }
  return record;
}

}  // namespace tracepick::diagrams
