#include "tracepick/apps/tracepick/run_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include <CLI/CLI.hpp>

#include "tracepick/apps/tracepick/command_util.h"
#include "tracepick/apps/tracepick/version.h"
#include "tracepick/common/random_generator.h"
#include "tracepick/diagrams/pick_metrics.h"
#include "tracepick/diagrams/pick_setup.h"
#include "tracepick/diagrams/pick_simulation.h"
#include "tracepick/perception/fcn/fcn_predictor.h"
#include "tracepick/perception/fcn/fcn_predictor_block.h"
#include "tracepick/perception/proposers/analytic_grasp_proposer.h"
#include "tracepick/perception/proposers/pen_grasp_proposer.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/hardware/hardware_plant.h"
#include "tracepick/plants/hardware/overdue_step_hold.h"
#include "tracepick/plants/hardware/depth_replay.h"
#include "tracepick/plants/hardware/port_log.h"
#include "tracepick/plants/hardware/port_recorder.h"
#include "tracepick/plants/hardware/recorded_cell.h"
#include "tracepick/plants/hardware/ur_robot_driver.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/pick/pick_motion_planner.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;
namespace names = plants::port_names;
namespace pen_ports = tracepen::pen_ports;

// Hides the touches a previous cycle already saw and numbers the rest from 1: the sequencer of a
// fresh cycle acts on any touch with a sequence above 0, and a pen source keeps its last press.
class TouchGate final : public systems::LeafSystem {
 public:
  explicit TouchGate(std::int64_t base) : base_(base) {
    DeclareAbstractInputPort<tracepen::PenTouch>(pen_ports::kTouch);
    DeclareAbstractOutputPort<tracepen::PenTouch>(
        pen_ports::kTouch, tracepen::PenTouch{},
        [this](const systems::Context& c, tracepen::PenTouch* y) {
          const auto& in = get_input_port(0).Eval<tracepen::PenTouch>(c);
          *y = in.sequence <= base_ ? tracepen::PenTouch{} : in;
          if (in.sequence > base_) y->sequence -= base_;
        },
        {input_port_ticket(0)});
  }

 private:
  std::int64_t base_;
};

// The record of a cycle from what the sequencer reports (no ground truth on a real cell).
diagrams::PickTrialRecord RecordOf(std::int64_t cycle, const std::string& policy, const pick::PickOutcome& outcome,
                                   double now) {
  diagrams::PickTrialRecord r;
  r.trial = cycle;
  r.policy = policy;
  r.success = outcome.done && outcome.success;
  r.cause = pick::PickCauseName(outcome.cause);
  r.message = outcome.message;
  diagrams::CopyOutcome(outcome, now, &r);
  r.pen_point_R = outcome.pen_point_R;
  r.picked_part_id = outcome.attached_part_id;
  return r;
}

std::string CycleLine(const diagrams::PickTrialRecord& r) {
  std::ostringstream s;
  s << "cycle " << r.trial + 1 << ": " << (r.success ? "picked" : "failed") << " (" << r.cause << ", " << r.gripper
    << ", " << std::fixed << std::setprecision(2) << r.cycle_time_s << " s)";
  if (!r.success && !r.message.empty()) s << ": " << r.message;
  return s.str();
}

// DIR/trials.jsonl, one line per cycle as it ends (a crash keeps the cycles before), and
// DIR/summary.json at the end.
class CycleOutput {
 public:
  CycleOutput(const std::string& dir, std::string policy, std::uint64_t seed)
      : dir_(dir), policy_(std::move(policy)), seed_(seed) {
    if (dir_.empty()) return;
    EnsureDirectory(dir_);
    out_.open(fs::path(dir_) / "trials.jsonl", std::ios::trunc);
    if (!out_) throw std::runtime_error((fs::path(dir_) / "trials.jsonl").string() + ": cannot open for writing");
  }
  void Add(const diagrams::PickTrialRecord& r) {
    records_.push_back(r);
    if (dir_.empty()) return;
    out_ << diagrams::TrialRecordToJsonLine(r) << "\n";
    out_.flush();
  }
  void Finish() {
    if (dir_.empty()) return;
    const diagrams::PickSummary summary = diagrams::Summarize(records_, policy_, seed_, TracepickVersion());
    WriteTextFile(fs::path(dir_) / "summary.json", diagrams::SummaryToJson(summary) + "\n");
  }

 private:
  std::string dir_;
  std::string policy_;
  std::uint64_t seed_;
  std::ofstream out_;
  std::vector<diagrams::PickTrialRecord> records_;
};

int RunBullet(const RunOptions& options, std::ostream& out) {
  if (!options.record.empty())
    throw std::invalid_argument("--record: only with --plant hardware or replay (it logs the hardware plant's ports)");
  if (!options.record_in.empty()) throw std::invalid_argument("--record-in: only with --plant replay");
  diagrams::PickSimulationConfig config =
      options.config.empty() ? diagrams::PickSimulationConfig{} : diagrams::LoadPickSimulationConfig(options.config);
  if (!options.policy.empty()) config.policy = diagrams::ParseProposerPolicy(options.policy);
  // --duration caps every cycle, and no cycle starts once the cycles so far used it up.
  if (options.duration > 0) config.trial_timeout = std::min(config.trial_timeout, options.duration);
  config.Validate();
  const diagrams::PickSimulation simulation(config, parts::PartCatalogue::LoadDefault(), options.seed);
  CycleOutput output(options.out, diagrams::to_string(config.policy), options.seed);
  double used = 0.0;
  for (int i = 0; i < options.cycles; ++i) {
    if (options.duration > 0 && used >= options.duration) {
      out << "stopped: --duration " << options.duration << " s passed after " << i << " cycles\n";
      break;
    }
    const systems::TrialInfo info{i, DeriveSeed(options.seed, static_cast<std::uint64_t>(i))};
    const diagrams::PickTrialRecord record = simulation.RunTrial(info);
    used += record.cycle_time_s;
    output.Add(record);
    out << CycleLine(record) << "\n";
  }
  output.Finish();
  return 0;
}

// Ctrl-C on a real cell: stop the arm through the driver rather than die and leave it to the
// servo program's stall watchdog.
std::atomic<bool> g_interrupted{false};
extern "C" void OnInterrupt(int) { g_interrupted = true; }

class InterruptHandlers {
 public:
  InterruptHandlers() {
    g_interrupted = false;
    previous_int_ = std::signal(SIGINT, OnInterrupt);
    previous_term_ = std::signal(SIGTERM, OnInterrupt);
  }
  ~InterruptHandlers() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

int RunHardware(const RunOptions& options, std::ostream& out, std::ostream& err) {
  if (options.config.empty()) throw std::invalid_argument("--config: --plant hardware needs the cell's cell.yaml");
  if (!options.record_in.empty()) throw std::invalid_argument("--record-in: only with --plant replay");
  const hardware::CellHardwareConfig cell = hardware::LoadCellConfig(options.config);
  diagrams::PickSimulationConfig pick =
      cell.pick_config.empty() ? diagrams::PickSimulationConfig{} : diagrams::LoadPickSimulationConfig(cell.pick_config);
  if (!options.policy.empty()) pick.policy = diagrams::ParseProposerPolicy(options.policy);
  pick.Validate();
  if (cell.plant.robot_cycles_itself)
    throw std::invalid_argument(
        options.config +
        ": robot.background_cycle: true: tracepick run steps the driver from the diagram, one target per "
        "controller cycle; a driver cycling on its own thread samples the diagram's targets out of step "
        "(refused accelerations within milliseconds on the loopback peers). Set background_cycle: false");
  if (cell.tracepen.source == "none")
    throw std::invalid_argument(options.config + ": tracepen: missing (tracepick run needs a pen source: udp or replay)");
  auto pen = std::make_shared<const hardware::PenSourceFactory>(cell.tracepen);
  CycleOutput output(options.out, diagrams::to_string(pick.policy), 0);
  HardwareRunOptions run_options;
  run_options.cycles = options.cycles;
  run_options.duration = options.duration;
  run_options.record = options.record;
  run_options.cell_geometry = cell.geometry;
  if (!options.record.empty()) {
    std::ofstream probe(options.record, std::ios::trunc);  // fail now, not after connecting
    if (!probe) throw std::runtime_error("--record: cannot open '" + options.record + "' for writing");
  }
  // What the diagram loads, loaded once before anything connects or moves: a missing or corrupt
  // model fails here, not after the movej to home.
  const motion::RobotModel model = motion::RobotModel::FromUrdfFile(
      cell.plant.urdf_path.empty() ? motion::FindModelFile("ur10/ur10.urdf") : cell.plant.urdf_path);
  if (pick.policy == diagrams::ProposerPolicy::kFcn) {
    perception::FcnPredictor::FromFiles(diagrams::ResolveModelPath(pick.suction_model),
                                        diagrams::ResolveModelPath(pick.grasp_model));
  }
  const InterruptHandlers handlers;
  run_options.interrupt = &g_interrupted;
  hardware::HardwareDrivers drivers = hardware::ConnectHardwareDrivers(cell);
  if (cell.home_q) {
    // The arm starts wherever the operator left it: one movej to home, so the pick diagram's
    // streamed targets start next to where they are planned from.
    auto* ur = dynamic_cast<hardware::UrRobotDriver*>(drivers.robot.get());
    if (!ur) throw std::logic_error("robot.home: the robot driver is not a UR driver");
    // movej goes straight in joint space: refuse it where that sweeps the arm, gripper or camera
    // through the table or the bin (the operator may have left the arm over or in it).
    const pick::PickMotionPlanner cell_model(model, diagrams::MakeCellChecker(model, cell.geometry, 0.0));
    std::string collision;
    if (!cell_model.IsStraightMoveFree(ur->state().q, *cell.home_q, &collision)) {
      throw std::runtime_error("robot.home: the movej from the arm's joints to home would hit the cell (table, bin): " +
                               collision + "; move the arm clear by hand first, or choose another home");
    }
    out << "moving to robot.home with movej at " << 100 * cell.movej_speed << " % of the " << cell.joint_limits
        << " limits\n";
    out.flush();
    try {
      ur->MoveJ(*cell.home_q, cell.movej_speed, &g_interrupted);
    } catch (const std::runtime_error& e) {
      if (g_interrupted) {
        err << "tracepick run: interrupted during the movej to robot.home; the arm was stopped\n";
        return 130;
      }
      err << "tracepick run: fault during the movej to robot.home: " << e.what() << "\n";
      return 1;
    }
  }
  HardwarePickRun run(pick, cell.joint_limits, std::move(drivers), pen, run_options);
  const HardwareRunResult result = run.Run([&](const diagrams::PickTrialRecord& r) {
    output.Add(r);
    out << CycleLine(r) << "\n";
    out.flush();
  });
  output.Finish();
  if (result.fault.active) {
    err << "tracepick run: fault (" << result.fault.source << "): " << result.fault.message << "\n";
    return 1;
  }
  if (result.interrupted) {
    err << "tracepick run: interrupted; the arm was stopped\n";
    return 130;
  }
  if (result.duration_passed) out << "stopped: --duration " << options.duration << " s passed\n";
  return 0;
}

// The pick diagram on a recorded hardware run: the cell.yaml of that run (pick config, limits,
// geometry, camera and pen replays), the log as robot and gripper.
int RunReplay(const RunOptions& options, std::ostream& out, std::ostream& err) {
  if (options.config.empty()) throw std::invalid_argument("--config: --plant replay needs the recorded run's cell.yaml");
  if (options.record_in.empty()) throw std::invalid_argument("--record-in: --plant replay needs the run's --record log");
  if (!(options.tolerance >= 0)) throw std::invalid_argument("--tolerance: must be >= 0");
  const hardware::CellHardwareConfig cell = hardware::LoadCellConfig(options.config);
  diagrams::PickSimulationConfig pick =
      cell.pick_config.empty() ? diagrams::PickSimulationConfig{} : diagrams::LoadPickSimulationConfig(cell.pick_config);
  if (!options.policy.empty()) pick.policy = diagrams::ParseProposerPolicy(options.policy);
  pick.Validate();
  if (cell.tracepen.source != "replay")
    throw std::invalid_argument(options.config + ": tracepen.source is " + cell.tracepen.source +
                                ": a replay needs the run's pen recording (tracepen: {source: replay, replay: FILE})");
  auto recorded = std::make_shared<hardware::RecordedCell>(hardware::LoadPortLog(options.record_in),
                                                           cell.plant.control_period, options.tolerance);
  if (!options.record.empty()) {
    // The replay's own log (to diff with the recording), never appended to the one replayed.
    if (fs::exists(options.record) && fs::equivalent(options.record, options.record_in))
      throw std::invalid_argument("--record: '" + options.record + "' is the --record-in log being replayed");
    std::ofstream probe(options.record, std::ios::trunc);
    if (!probe) throw std::runtime_error("--record: cannot open '" + options.record + "' for writing");
  }
  if (!recorded->divergence().commands_recorded)
    err << "tracepick run: " << options.record_in << " has no commands (format 1): divergence is not checked\n";
  hardware::HardwareDrivers drivers;
  drivers.options = cell.plant;
  drivers.options.robot_cycles_itself = false;  // lock-step on the log
  drivers.robot = recorded;
  drivers.gripper = recorded;
  if (cell.camera_type != "replay")
    throw std::invalid_argument(options.config + ": camera.type is " + cell.camera_type +
                                ": a replay needs the run's depth recording (camera: {type: replay, replay: FILE})");
  drivers.camera = std::make_shared<hardware::DepthReplaySource>(cell.camera_replay);
  HardwareRunOptions run_options;
  run_options.cycles = options.cycles;
  // The log's end ends the replay (a diverged diagram may not finish its cycles in it).
  run_options.duration = options.duration > 0 ? std::min(options.duration, recorded->end_time()) : recorded->end_time();
  run_options.record = options.record;
  run_options.cell_geometry = cell.geometry;
  run_options.before_step = [recorded](double t) { recorded->BeginStep(t); };
  CycleOutput output(options.out, diagrams::to_string(pick.policy), 0);
  auto pen = std::make_shared<const hardware::PenSourceFactory>(cell.tracepen);
  HardwarePickRun run(pick, cell.joint_limits, std::move(drivers), pen, run_options);
  const HardwareRunResult result = run.Run([&](const diagrams::PickTrialRecord& r) {
    output.Add(r);
    out << CycleLine(r) << "\n";
  });
  output.Finish();
  const hardware::ReplayDivergence d = recorded->divergence();
  std::string report = options.divergence;
  if (report.empty() && !options.out.empty()) report = (fs::path(options.out) / "divergence.json").string();
  if (!report.empty()) WriteTextFile(report, d.ToJson() + "\n");
  if (result.fault.active && result.fault.source != "run")
    out << "replay: the recorded run's fault (" << result.fault.source << "): " << result.fault.message << "\n";
  if (d.joint_diverged) {
    out << "replay: joint commands diverged at t = " << d.joint_time << " s: joint " << d.joint << " by "
        << d.joint_magnitude << " rad (recorded " << d.joint_recorded << ", replayed " << d.joint_replayed << "), "
        << d.joint_diverged_steps << " of " << d.compared << " steps, at most " << d.max_joint_magnitude << " rad\n";
  }
  if (d.gripper_diverged) {
    out << "replay: gripper goal diverged at t = " << d.gripper_time << " s: " << d.gripper_field << " recorded "
        << d.gripper_recorded << ", replayed " << d.gripper_replayed << "\n";
  }
  if (!d.commands_recorded)
    out << "replay: the log has no commands (format 1): nothing compared\n";
  else if (!d.diverged())
    out << "replay: the commands match the recording over " << d.compared << " steps\n";
  return d.diverged() ? 3 : 0;
}

}  // namespace

struct HardwarePickRun::Cycle {
  diagrams::PickDiagram pick;
  const hardware::HardwarePlant* plant{nullptr};
  const systems::Diagram* pen_diagram{nullptr};
  const systems::System* pen_source{nullptr};  // inside pen_diagram
};

HardwarePickRun::HardwarePickRun(diagrams::PickSimulationConfig pick, const std::string& joint_limits,
                                 hardware::HardwareDrivers drivers, std::shared_ptr<const hardware::PenSourceFactory> pen,
                                 HardwareRunOptions options)
    : pick_(std::move(pick)), drivers_(std::move(drivers)), pen_(std::move(pen)), options_(std::move(options)) {
  pick_.Validate();
  if (!drivers_.robot) throw std::invalid_argument("HardwarePickRun: no robot driver");
  if (!pen_) throw std::invalid_argument("HardwarePickRun: no pen source");
  if (options_.cycles < 1) throw std::invalid_argument("--cycles: " + std::to_string(options_.cycles) + " must be >= 1");
  const bullet::CellConfig& cell = options_.cell_geometry;
  const std::string urdf =
      drivers_.options.urdf_path.empty() ? motion::FindModelFile("ur10/ur10.urdf") : drivers_.options.urdf_path;
  const motion::RobotModel model = motion::RobotModel::FromUrdfFile(urdf);
  const motion::Vector6d q_now = drivers_.robot->state().q;
  // The driver refuses what its limits forbid: plan within the same set.
  setup_ = diagrams::MakePickDiagramSetup(pick_, model, cell, parts::PartCatalogue::LoadDefault(), joint_limits, q_now,
                                          drivers_.options.control_period);
  setup_.X_RP = pen_->X_RP();
  // Cycles run here one after another, each from its touch request to its release: none asks for
  // the next touch early, so none may end its time at the lift (the simulation's touch_ahead).
  setup_.sequencer.touch_ahead = false;
  setup_.sequencer.begin_with_previous_transfer = false;
  if (drivers_.camera)
    if (const auto k = drivers_.camera->intrinsics()) setup_.intrinsics = *k;
  setup_.q_initial = q_now;
  // No injected faults on a real cell: its own are enough.
  predictor_ = diagrams::MakeFcnPredictor(pick_, setup_);
}

HardwarePickRun::~HardwarePickRun() = default;

std::unique_ptr<systems::System> HardwarePickRun::MakeProposer() const {
  switch (pick_.policy) {
    case diagrams::ProposerPolicy::kFcn:
      return std::make_unique<perception::FcnPredictorBlock>(
          std::static_pointer_cast<const perception::FcnPredictor>(predictor_));
    case diagrams::ProposerPolicy::kPen: return std::make_unique<perception::PenGraspProposer>();
    case diagrams::ProposerPolicy::kAnalytic: return std::make_unique<perception::AnalyticGraspProposer>();
  }
  throw std::logic_error("unknown proposer policy");
}

std::unique_ptr<HardwarePickRun::Cycle> HardwarePickRun::BuildCycle(const Eigen::VectorXd& q_initial,
                                                                     std::int64_t touch_base, bool append_record) const {
  auto cycle = std::make_unique<Cycle>();
  // The plant, with the port recorder beside it in a small diagram when recording (the pick
  // diagram takes any system with the plant ports).
  std::unique_ptr<systems::System> plant_system;
  {
    auto plant = drivers_.MakePlant();
    cycle->plant = plant.get();
    if (options_.record.empty()) {
      plant_system = std::move(plant);
    } else {
      systems::DiagramBuilder b("cell");
      auto* p = b.AddNamedSystem("hardware", std::move(plant));
      auto* recorder =
          b.AddNamedSystem<hardware::PortRecorder>("recorder", options_.record, drivers_.options.control_period, append_record);
      for (const char* port : {names::kJointPosition, names::kJointVelocity, names::kXRTcp, names::kGripperState, "fault"})
        b.Connect(p->GetOutputPort(port), recorder->GetInputPort(port));
      for (const char* port : {names::kJointPositionCommand, names::kJointVelocityCommand, names::kGripperCommand})
        b.ExportInput(p->GetInputPort(port), port);
      // The diagram's commands too, so a replay can compare its own (RecordedCell).
      for (const char* port : {names::kJointPositionCommand, names::kGripperCommand})
        b.ConnectInput(port, recorder->GetInputPort(port));
      for (const char* port : {names::kJointPosition, names::kJointVelocity, names::kGripperState, names::kXRTcp,
                               names::kXRTcpS, names::kXRTcpC, names::kCameraFrame, "fault"})
        b.ExportOutput(p->GetOutputPort(port), port);
      plant_system = b.Build();
    }
  }
  // The pen source behind the touch gate.
  std::unique_ptr<systems::Diagram> pen_diagram;
  {
    systems::DiagramBuilder b("pen");
    auto* source = b.AddNamedSystem("source", pen_->Make());
    auto* gate = b.AddNamedSystem<TouchGate>("touch_gate", touch_base);
    b.Connect(source->GetOutputPort(pen_ports::kTouch), gate->GetInputPort(pen_ports::kTouch));
    b.ExportOutput(gate->GetOutputPort(pen_ports::kTouch), pen_ports::kTouch);
    b.ExportOutput(source->GetOutputPort(pen_ports::kXPT), pen_ports::kXPT);
    b.ExportOutput(source->GetOutputPort(pen_ports::kTrackingValid), pen_ports::kTrackingValid);
    cycle->pen_source = source;
    pen_diagram = b.Build();
    cycle->pen_diagram = pen_diagram.get();
  }
  diagrams::PickDiagramSetup setup = setup_;
  setup.q_initial = q_initial;
  cycle->pick = diagrams::BuildPickDiagram(setup, std::move(plant_system), std::move(pen_diagram), MakeProposer());
  return cycle;
}

HardwareRunResult HardwarePickRun::Run(const std::function<void(const diagrams::PickTrialRecord&)>& on_cycle) {
  HardwareRunResult result;
  hardware::RobotInterface& robot = *drivers_.robot;
  const double h = drivers_.options.control_period;
  const bool real_time = !options_.before_step;
  const std::string policy = diagrams::to_string(pick_.policy);
  std::int64_t k = 0;  // control steps so far: plant time k * h (no drift over long runs)
  Eigen::VectorXd q_hold = robot.state().q;
  std::int64_t touch_base = 0;
  auto wall_next = std::chrono::steady_clock::now();
  const auto wall_period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(h));
  std::string stop_reason = "the run ended";
  // Real time: a step that runs long (the capture) must not starve the robot (see
  // OverdueStepHold); 1.5 periods of grace stay inside the servo program's 3-cycle stall limit.
  std::unique_ptr<hardware::OverdueStepHold> hold;
  if (real_time)
    hold = std::make_unique<hardware::OverdueStepHold>(robot, !drivers_.options.robot_cycles_itself, h, 1.5 * h,
                                                       options_.max_step_hold);
  try {
    for (int c = 0; c < options_.cycles; ++c) {
      // On a real cell the arm keeps getting its target while the next diagram is built.
      if (hold) hold->Begin(q_hold);
      std::unique_ptr<Cycle> cycle = BuildCycle(q_hold, touch_base, /*append_record=*/true);
      if (hold) hold->End();
      wall_next = std::chrono::steady_clock::now();
      const systems::Diagram& diagram = *cycle->pick.diagram;
      std::unique_ptr<systems::Context> owned = diagram.CreateDefaultContext();
      owned->SetTime(static_cast<double>(k) * h);
      // Which plant-side context holds the HardwarePlant (it may sit inside the recorder diagram).
      const systems::System& plant_in_pick = *cycle->pick.plant;
      cycle->plant->ReadRobotState(&diagram.GetMutableSubsystemContext(*cycle->plant, owned.get()));
      systems::Simulator simulator(diagram, std::move(owned));
      simulator.Initialize();
      const auto& outcome_port = diagram.GetOutputPort("outcome");
      bool stop = false;
      while (true) {
        const double t = static_cast<double>(k) * h;
        if (options_.before_step) {
          options_.before_step(t);
        } else if (drivers_.options.robot_cycles_itself) {
          // The driver keeps the robot's rhythm on its own thread; the diagram follows the wall clock
          // (late: skip ahead rather than run steps back to back).
          wall_next = std::max(wall_next + wall_period, std::chrono::steady_clock::now());
          std::this_thread::sleep_until(wall_next);
        }  // else the plant's update waits for the robot's next state package
        if (hold) {
          const Eigen::VectorXd q_next = plant_in_pick.GetInputPort(names::kJointPositionCommand)
                                             .Eval(diagram.GetSubsystemContext(plant_in_pick, simulator.get_context()));
          hold->Begin(q_next, q_next == q_hold);
          q_hold = q_next;
        }
        simulator.AdvanceTo(static_cast<double>(k + 1) * h);
        if (hold) hold->End();
        ++k;
        ++result.steps;
        const systems::Context& context = simulator.get_context();
        const double now = context.get_time();
        const auto& fault = plant_in_pick.GetOutputPort("fault").Eval<hardware::HardwareFault>(
            diagram.GetSubsystemContext(plant_in_pick, context));
        const auto& outcome = outcome_port.Eval<pick::PickOutcome>(context);
        diagrams::PickTrialRecord record;
        bool ended = false;
        if (fault.active) {
          record = RecordOf(c, policy, outcome, now);
          record.success = false;
          record.cause = "hardware_fault";
          record.message = fault.source + ": " + fault.message;
          result.fault = fault;
          ended = stop = true;
        } else if (outcome.done) {
          record = RecordOf(c, policy, outcome, now);
          ended = true;
        } else if (options_.interrupt && options_.interrupt->load()) {
          record = RecordOf(c, policy, outcome, now);
          record.success = false;
          record.cause = "interrupted";
          record.message = std::string("the run was interrupted in phase ") + pick::PickPhaseName(outcome.phase);
          result.interrupted = true;
          stop_reason = "interrupted";
          ended = stop = true;
        } else if (options_.duration > 0 && now >= options_.duration - 1e-9) {
          record = RecordOf(c, policy, outcome, now);
          record.success = false;
          record.cause = "timeout";
          record.message = "the run's --duration of " + std::to_string(options_.duration) + " s passed in phase " +
                           pick::PickPhaseName(outcome.phase);
          result.duration_passed = true;
          stop_reason = "--duration passed";
          ended = stop = true;
        }
        if (!ended) continue;
        result.records.push_back(record);
        if (on_cycle) on_cycle(record);
        break;
      }
      const systems::Context& end = simulator.get_context();
      q_hold = plant_in_pick.GetInputPort(names::kJointPositionCommand).Eval(diagram.GetSubsystemContext(plant_in_pick, end));
      touch_base = cycle->pen_source->GetOutputPort(pen_ports::kTouch)
                       .Eval<tracepen::PenTouch>(diagram.GetSubsystemContext(*cycle->pen_source, end))
                       .sequence;
      result.end_time = end.get_time();
      if (stop) break;
    }
  } catch (const std::exception& e) {
    hold.reset();
    robot.Fault("run", std::string("the run failed: ") + e.what());
    throw;
  }
  hold.reset();
  // Nothing moves after the run: the stop goes out on both paths, as for any fault.
  if (!result.fault.active) robot.Fault("run", stop_reason + ": stopping the arm");
  return result;
}

CLI::App* AddRunCommand(CLI::App* parent, RunOptions* options) {
  CLI::App* app = parent->add_subcommand(
      "run", "Run the pick diagram on one cell: the simulated one (--plant bullet), the real one (--plant hardware) "
             "or a recorded run of the real one (--plant replay)");
  app->add_option("--plant", options->plant,
                  "bullet (simulation), hardware (the cell in --config) or replay (a --record-in log of a hardware run)")
      ->check(CLI::IsMember({"bullet", "hardware", "replay"}));
  app->add_option("--config", options->config,
                  "hardware: the cell.yaml (required); bullet: a simulate config YAML (default: the thesis scenario)")
      ->type_name("FILE");
  app->add_option("--policy", options->policy, "Proposer: fcn, pen or analytic (default: the config's)")
      ->check(CLI::IsMember({"fcn", "pen", "analytic"}));
  app->add_option("--cycles", options->cycles, "Pick cycles to run")->check(CLI::Range(1, 1000000));
  app->add_option("--duration", options->duration, "Hard limit of simulated / real seconds (0: none)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--record", options->record, "hardware / replay: log the measured ports and the commands as JSON lines")
      ->type_name("FILE.jsonl");
  app->add_option("--record-in", options->record_in, "replay: the --record log of the hardware run to replay")
      ->type_name("FILE.jsonl");
  app->add_option("--divergence", options->divergence,
                  "replay: write where the commands diverge from the recording (default: DIR/divergence.json with --out)")
      ->type_name("FILE.json");
  app->add_option("--tolerance", options->tolerance, "replay: rad a joint command may differ from the recorded one")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--out", options->out, "Write DIR/trials.jsonl (one line per cycle) and DIR/summary.json")
      ->type_name("DIR");
  app->add_option("--seed", options->seed, "bullet: base seed (cycle i runs trial i of tracepick simulate)");
  return app;
}

int RunRun(const RunOptions& options, std::ostream& out, std::ostream& err) {
  if (options.cycles < 1) throw std::invalid_argument("--cycles: " + std::to_string(options.cycles) + " must be >= 1");
  if (options.plant == "bullet") return RunBullet(options, out);
  if (options.plant == "hardware") return RunHardware(options, out, err);
  if (options.plant == "replay") return RunReplay(options, out, err);
  throw std::invalid_argument("--plant: '" + options.plant + "' is not bullet, hardware or replay");
}

}  // namespace tracepick::apps
