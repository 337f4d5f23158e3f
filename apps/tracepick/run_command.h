#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "tracepick/diagrams/pick_diagram.h"
#include "tracepick/diagrams/pick_simulation_config.h"
#include "tracepick/diagrams/pick_trial_record.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/hardware/cell_config_yaml.h"
#include "tracepick/plants/hardware/hardware_fault.h"
#include "tracepick/plants/hardware/tracepen_config.h"

namespace CLI {
class App;
}

namespace tracepick::apps {

struct RunOptions {
  std::string plant{"bullet"};  ///< bullet | hardware | replay
  std::string config;           ///< hardware: cell.yaml (required); bullet: simulate config ("" = default)
  std::string policy;           ///< fcn | pen | analytic ("" = the pick config's)
  int cycles{1};
  double duration{0.0};         ///< s of simulated / real time; <= 0: no limit
  std::string record;           ///< hardware / replay: port recorder JSON lines (port_log.h)
  std::string out;              ///< DIR/trials.jsonl + DIR/summary.json ("" = none)
  std::uint64_t seed{1};        ///< bullet: the scene / operator seed (cycle i = trial i)
  std::string record_in;        ///< replay: the --record log of the hardware run to replay
  std::string divergence;       ///< replay: the divergence report JSON ("" = DIR/divergence.json with --out, else none)
  double tolerance{1e-9};       ///< replay: rad a joint command may differ from the recorded one
};

/// Adds `run`: the pick diagram on one cell, cycle after cycle: `--plant bullet` in the
/// simulated cell (PickSimulation's scene and operator), `--plant hardware --config cell.yaml`
/// on the real one (HardwarePickRun).
CLI::App* AddRunCommand(CLI::App* parent, RunOptions* options);
/// `--plant replay --config cell.yaml --record-in LOG`: the same pick diagram on a recorded
/// hardware run (hardware::RecordedCell: the log's measured ports, the cell's depth and pen
/// replays), reporting where its commands diverge from the recorded ones.
///
/// Runs it; one line per cycle on `out`. Returns 0 when the cycles ran (or --duration passed),
/// 1 when a hardware fault latched (printed on `err`), 130 when SIGINT / SIGTERM ended a
/// hardware run (the arm stopped first), 3 when a replay's commands diverged from the
/// recording. Throws for bad options or config, before anything connects or moves.
int RunRun(const RunOptions& options, std::ostream& out, std::ostream& err);

/// How HardwarePickRun runs.
struct HardwareRunOptions {
  int cycles{1};
  double duration{0.0};  ///< s of plant time from the start; <= 0: no limit
  std::string record;    ///< PortRecorder log of the plant's ports and the diagram's commands ("" = none)
  /// Called before every control step with the time the step starts at. Set: lock-step (tests
  /// let the fake controller answer here; no wall clock). Empty: real time, paced by the
  /// robot's state packages (driver cycled by the plant), or by the wall clock with a driver on
  /// its own thread (which then samples the targets out of step: RunRun refuses that).
  std::function<void(double t)> before_step;
  /// Checked every control step: set (by a SIGINT / SIGTERM handler, or a test) to end the run
  /// at once, the arm stopped. Null: not interruptible.
  const std::atomic<bool>* interrupt{nullptr};
  /// Real time: s a diagram step may hold the robot at its last target before the watchdogs may
  /// judge it (hardware::OverdueStepHold).
  double max_step_hold{1.0};
  /// The cell's geometry for the motion planner (table, bin: cell.yaml's `cell:` section); the
  /// default is the simulated cell's layout.
  bullet::CellConfig cell_geometry;
};

/// What a hardware run did.
struct HardwareRunResult {
  /// One per cycle started: the sequencer's outcome (no ground truth on a real cell); a cycle cut
  /// short by a fault has cause "hardware_fault", one cut by --duration "timeout", one
  /// interrupted "interrupted".
  std::vector<diagrams::PickTrialRecord> records;
  hardware::HardwareFault fault;  ///< active: the run stopped on this latched fault
  bool duration_passed{false};
  bool interrupted{false};        ///< HardwareRunOptions::interrupt ended it
  std::int64_t steps{0};          ///< control steps run
  double end_time{0.0};           ///< s of plant time
};

/// The pick diagram (BuildPickDiagram) on connected hardware drivers, one diagram per cycle (the
/// sequencer runs one cycle; the drivers, the pen stream and the recording go on across cycles,
/// and plant time continues so a pen recording replays on). The motion planner's obstacles are
/// the table and bin of options.cell_geometry, its limits the cell's named set. At the end of the run (cycles done, --duration passed, fault) the robot
/// driver latches a stop ("run" fault unless another came first), so nothing moves afterwards.
class HardwarePickRun {
 public:
  /// Builds the motion planner and the ready / place poses, loads the proposer's models. Throws
  /// std::runtime_error / std::invalid_argument naming what is wrong, before anything moves.
  HardwarePickRun(diagrams::PickSimulationConfig pick, const std::string& joint_limits, hardware::HardwareDrivers drivers,
                  std::shared_ptr<const hardware::PenSourceFactory> pen, HardwareRunOptions options);
  ~HardwarePickRun();

  /// Runs the cycles; `on_cycle` gets each record as its cycle ends.
  HardwareRunResult Run(const std::function<void(const diagrams::PickTrialRecord&)>& on_cycle = {});
  const diagrams::PickDiagramSetup& setup() const { return setup_; }

 private:
  struct Cycle;
  std::unique_ptr<Cycle> BuildCycle(const Eigen::VectorXd& q_initial, std::int64_t touch_base, bool append_record) const;
  std::unique_ptr<systems::System> MakeProposer() const;

  diagrams::PickSimulationConfig pick_;
  hardware::HardwareDrivers drivers_;
  std::shared_ptr<const hardware::PenSourceFactory> pen_;
  HardwareRunOptions options_;
  diagrams::PickDiagramSetup setup_;
  std::shared_ptr<const void> predictor_;  // perception::FcnPredictor, kept out of this header
};

}  // namespace tracepick::apps
