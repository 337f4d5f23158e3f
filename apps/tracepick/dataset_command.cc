#include "tracepick/apps/tracepick/dataset_command.h"

#include <CLI/CLI.hpp>

#include "tracepick/perception/dataset/toy_dataset.h"

namespace tracepick::apps {

CLI::App* AddDatasetCommand(CLI::App* parent, ToyDatasetOptions* options) {
  CLI::App* dataset = parent->add_subcommand("dataset", "Datasets for the FCN (see 'tracepick dataset toy --help')");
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

}  // namespace tracepick::apps
