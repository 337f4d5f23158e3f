#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

struct ToyDatasetOptions {
  std::string out;
  int frames_per_part{40};
  std::uint64_t seed{1};
  double noise_m{0.0};   ///< Gaussian depth noise sigma
  double holes{0.0};     ///< fraction of invalid (0) depth pixels
};

/// Adds `dataset` with the subcommand `toy`: writes a small generated dataset (boxes and
/// cylinders on a table, exact depth, correct suction and grasp labels) in the thesis layout
/// (perception/dataset/toy_dataset.h), to try `tracepick train` and `tracepick evaluate` without
/// recorded data. Returns the `dataset toy` subcommand; fills `options` when parsed.
CLI::App* AddDatasetCommand(CLI::App* parent, ToyDatasetOptions* options);

/// Writes the toy dataset; a one-line summary to `out`. Returns the exit status (0); throws
/// std::exception on bad options or unwritable output.
int RunToyDataset(const ToyDatasetOptions& options, std::ostream& out);

struct GenerateDatasetOptions {
  std::string parts;  ///< catalogue YAML; empty = the default catalogue (the five thesis parts)
  std::string out;
  std::uint64_t seed{1};
  int scenes{2};      ///< per part
  int views{12};      ///< dome views per scene
  int bin_scenes{0};  ///< mixed-bin recordings (DIR/bin/scene_NNN)
  int bin_parts{6};   ///< parts per bin
  bool noise{false};  ///< RealSense depth noise on the saved depth
  int width{640};
  int height{480};
  // Dome geometry (thesis eq. 3.1-3.3, a = b = c = radius); negative = the generator's default.
  double dome_radius{-1.0};       ///< m, table scenes (around the settled part)
  double zenith_min_deg{-1.0};
  double zenith_max_deg{-1.0};
  double bin_dome_radius{-1.0};   ///< m, bin scenes (around the bin floor centre)
  double bin_zenith_min_deg{-1.0};
  double bin_zenith_max_deg{-1.0};
  int labels_per_pad{-1};         ///< best visible labels kept per pad and part in a frame; < 0 = default
  int grasps_per_part{-1};        ///< best free jaw grasps (graspO) kept per part in a frame; 0 = none, < 0 = default
  /// Only the views the pick cell's UR10 can take with its eye-in-hand camera (collision-free
  /// IK of tcp_c against the table and the bin); the others are reported and left out.
  bool robot_camera{false};
};

/// Adds `generate` under the `dataset` subcommand AddDatasetCommand made (call that first):
/// single parts settled on the table in the Bullet plant, rendered from a dome of views, with
/// suction labels computed from geometry (plants/synthetic/dataset_generator.h). Returns it.
CLI::App* AddDatasetGenerateCommand(CLI::App* parent, GenerateDatasetOptions* options);

/// Generates the dataset with a progress bar on `err` (redrawn in place when `interactive`); a
/// summary (frames written / skipped, labels per part and pad, per-part problems) on `out`.
/// Returns 0; throws std::exception on bad options or unwritable output.
int RunDatasetGenerate(const GenerateDatasetOptions& options, std::ostream& out, std::ostream& err, bool interactive);

}  // namespace tracepick::apps
