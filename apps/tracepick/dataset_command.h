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

}  // namespace tracepick::apps
