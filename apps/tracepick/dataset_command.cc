#include "tracepick/apps/tracepick/dataset_command.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "tracepick/apps/tracepick/progress_bar.h"
#include "tracepick/diagrams/pick_setup.h"
#include "tracepick/perception/dataset/toy_dataset.h"
#include "tracepick/plants/synthetic/dataset_generator.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/pick/pick_motion_planner.h"

namespace tracepick::apps {

CLI::App* AddDatasetCommand(CLI::App* parent, ToyDatasetOptions* options) {
  CLI::App* dataset = parent->add_subcommand("dataset", "Datasets for the FCN (see 'tracepick dataset toy --help', 'tracepick dataset generate --help')");
  dataset->require_subcommand(1);
  CLI::App* toy = dataset->add_subcommand(
      "toy", "Write a small generated dataset (boxes and cylinders, exact depth and labels) in the thesis layout");
  toy->add_option("--out", options->out, "Dataset folder (created; files of the same names are overwritten)")
      ->type_name("DIR")
      ->required();
  toy->add_option("--frames-per-part", options->frames_per_part, "Frames per part type (box, cylinder)")
      ->check(CLI::Range(1, 100000));
  toy->add_option("--seed", options->seed, "Seed: the same seed writes the same dataset");
  toy->add_option("--noise", options->noise_m, "Gaussian depth noise sigma (m)")->check(CLI::Range(0.0, 0.1));
  toy->add_option("--holes", options->holes, "Fraction of invalid (0) depth pixels")->check(CLI::Range(0.0, 0.9));
  return toy;
}

int RunToyDataset(const ToyDatasetOptions& options, std::ostream& out) {
  perception::ToyDatasetConfig config;
  config.frames_per_part = options.frames_per_part;
  config.seed = options.seed;
  config.depth_noise_sigma_m = options.noise_m;
  config.hole_fraction = options.holes;
  config.Validate();
  const perception::ToyDatasetSummary summary = perception::WriteToyDataset(options.out, config);
  out << "wrote " << summary.frames << " frames (" << summary.suction_labels << " suction and "
      << summary.grasp_labels << " grasp labels) to " << options.out << "\n";
  return 0;
}

CLI::App* AddDatasetGenerateCommand(CLI::App* parent, GenerateDatasetOptions* options) {
  CLI::App* dataset = parent->get_subcommand("dataset");
  CLI::App* gen = dataset->add_subcommand(
      "generate",
      "Generate a labelled dataset from a part catalogue: parts settled on the table in the Bullet plant, "
      "a dome of camera views, suction labels (L/M/S) and antipodal jaw grasps (graspO) computed from the part "
      "geometry");
  gen->add_option("--parts", options->parts, "Part catalogue YAML (default: the five thesis parts)")->type_name("CATALOGUE");
  gen->add_option("--out", options->out, "Dataset folder (created; finished frames are kept: a rerun resumes)")
      ->type_name("DIR")
      ->required();
  gen->add_option("--seed", options->seed, "Seed: the same seed writes the same dataset");
  gen->add_option("--scenes", options->scenes, "Scenes (recordings) per part")->check(CLI::Range(1, 100000));
  gen->add_option("--views", options->views, "Dome views (frames) per scene")->check(CLI::Range(1, 10000));
  gen->add_option("--bin-scenes", options->bin_scenes, "Clutter recordings: parts of the catalogue dropped into the bin")
      ->check(CLI::Range(0, 100000));
  gen->add_option("--bin-parts", options->bin_parts, "Parts per bin scene")->check(CLI::Range(1, 100));
  gen->add_flag("--noise", options->noise, "Apply the RealSense depth noise model to the saved depth");
  gen->add_option("--width", options->width, "Image width (px); the D435i 640x480 depth intrinsics are scaled")
      ->check(CLI::Range(16, 4096));
  gen->add_option("--height", options->height, "Image height (px)")->check(CLI::Range(16, 4096));
  // The pick looks straight down from ~0.45 m: these let the views match that.
  const synthetic::GeneratorOptions defaults;
  const double deg = 180.0 / M_PI;
  const auto num = [](double v) {
    std::ostringstream os;
    os << std::round(v * 1000.0) / 1000.0;
    return os.str();
  };
  gen->add_option("--dome-radius", options->dome_radius,
                  "Table scenes: dome radius in m (a = b = c), camera distance to the part (default " +
                      num(defaults.dome.a) + ")")
      ->check(CLI::Range(0.05, 5.0));
  gen->add_option("--zenith-min", options->zenith_min_deg,
                  "Table scenes: smallest dome zenith angle in degrees (0 = straight down; default " +
                      num(defaults.dome.zenith_min * deg) + ")")
      ->check(CLI::Range(0.0, 180.0));
  gen->add_option("--zenith-max", options->zenith_max_deg,
                  "Table scenes: largest dome zenith angle in degrees (default " +
                      num(defaults.dome.zenith_max * deg) + ")")
      ->check(CLI::Range(0.0, 180.0));
  gen->add_option("--bin-dome-radius", options->bin_dome_radius,
                  "Bin scenes: dome radius in m around the bin floor centre (default " +
                      num(defaults.bin_dome.a) + ")")
      ->check(CLI::Range(0.05, 5.0));
  gen->add_option("--bin-zenith-min", options->bin_zenith_min_deg,
                  "Bin scenes: smallest dome zenith angle in degrees (default " +
                      num(defaults.bin_dome.zenith_min * deg) + ")")
      ->check(CLI::Range(0.0, 180.0));
  gen->add_option("--bin-zenith-max", options->bin_zenith_max_deg,
                  "Bin scenes: largest dome zenith angle in degrees (default " +
                      num(defaults.bin_dome.zenith_max * deg) + ")")
      ->check(CLI::Range(0.0, 180.0));
  gen->add_option("--labels-per-pad", options->labels_per_pad,
                  "Best-ranked visible suction labels kept per pad size and part in a frame (default " +
                      num(defaults.projection.max_points_per_pad) +
                      "; training makes one crop per label)")
      ->check(CLI::Range(0, 10000));
  gen->add_option("--grasps-per-part", options->grasps_per_part,
                  "Best-ranked free antipodal jaw grasps (graspO lines) kept per part in a frame (default " +
                      num(defaults.grasp_projection.max_grasps) + "; 0 = no grasp labels)")
      ->check(CLI::Range(0, 10000));
  gen->add_flag("--robot-camera", options->robot_camera,
                "Only views the pick cell's UR10 can take with its eye-in-hand camera (collision-free IK against "
                "the table and the bin); the others are listed as problems (default: a free camera)");
  return gen;
}

int RunDatasetGenerate(const GenerateDatasetOptions& options, std::ostream& out, std::ostream& err, bool interactive) {
  const parts::PartCatalogue catalogue =
      options.parts.empty() ? parts::PartCatalogue::LoadDefault() : parts::PartCatalogue::LoadFile(options.parts);
  synthetic::GeneratorOptions g;
  g.out = options.out;
  g.seed = options.seed;
  g.scenes = options.scenes;
  g.views = options.views;
  g.noise = options.noise;
  g.bin_scenes = options.bin_scenes;
  g.bin_parts = options.bin_parts;
  const double rad = M_PI / 180.0;
  if (options.dome_radius > 0) g.dome.a = g.dome.b = g.dome.c = options.dome_radius;
  if (options.zenith_min_deg >= 0) g.dome.zenith_min = options.zenith_min_deg * rad;
  if (options.zenith_max_deg >= 0) g.dome.zenith_max = options.zenith_max_deg * rad;
  if (options.bin_dome_radius > 0) g.bin_dome.a = g.bin_dome.b = g.bin_dome.c = options.bin_dome_radius;
  if (options.bin_zenith_min_deg >= 0) g.bin_dome.zenith_min = options.bin_zenith_min_deg * rad;
  if (options.bin_zenith_max_deg >= 0) g.bin_dome.zenith_max = options.bin_zenith_max_deg * rad;
  if (options.labels_per_pad >= 0) g.projection.max_points_per_pad = options.labels_per_pad;
  if (options.grasps_per_part >= 0) g.grasp_projection.max_grasps = options.grasps_per_part;
  if (options.robot_camera) {
    // The simulated pick cell's arm and obstacles (W = R); IK from the cell's start configuration.
    const bullet::CellConfig cell;
    const motion::RobotModel model = motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"));
    const auto robot =
        std::make_shared<const pick::PickMotionPlanner>(model, diagrams::MakeCellChecker(model, cell, 0.0));
    const motion::Vector6d seed = cell.initial_q;
    g.camera_reachable = [robot, seed](const Eigen::Isometry3d& X_WC, std::string* why) {
      const pick::FrameIk ik = robot->Solve("tcp_c", X_WC, seed);
      if (!ik.ok && why) *why = "the robot cannot take this view: " + ik.reason;
      return ik.ok;
    };
  }
  const perception::CameraIntrinsics d435 = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  const double sx = options.width / 640.0, sy = options.height / 480.0;
  g.intrinsics = perception::CameraIntrinsics(options.width, options.height, d435.fx() * sx, d435.fy() * sy,
                                              (d435.cx() + 0.5) * sx - 0.5, (d435.cy() + 0.5) * sy - 0.5);
  ProgressBar::Options bar_options;
  bar_options.label = "dataset";
  bar_options.unit = "frames";
  bar_options.interactive = interactive;
  const int total = (catalogue.size() * options.scenes + options.bin_scenes) * options.views;
  ProgressBar bar(err, total, bar_options);
  const synthetic::GeneratorSummary summary =
      synthetic::GenerateDataset(catalogue, g, [&](int done, int) { bar.Update(done); });
  bar.Finish();
  out << "wrote " << summary.frames_written << " frames (" << summary.frames_skipped << " already there) of "
      << summary.scenes << " new scenes to " << options.out << "\n";
  if (options.robot_camera) out << summary.views_unreachable << " views the robot cannot take were left out\n";
  for (const auto& [key, count] : summary.suction_labels) out << "  " << key << ": " << count << " labels\n";
  if (!summary.problems.empty()) {
    out << summary.problems.size() << " problem(s):\n";
    for (const std::string& p : summary.problems) out << "  " << p << "\n";
  }
  return 0;
}

}  // namespace tracepick::apps
