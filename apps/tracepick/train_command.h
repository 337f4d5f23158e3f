#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

struct TrainOptions {
  std::string data;                 ///< dataset root (perception/dataset/dataset.h layout)
  std::string model{"suction"};     ///< suction | grasp
  int epochs{70};                   ///< thesis 5.1
  std::uint64_t seed{0};
  std::string out;                  ///< model file; metadata, losses.csv, losses.png next to it
  int batch_size{16};
  double learning_rate{1e-3};
  int patience{0};                  ///< early stopping; 0 = off
  double validation_fraction{0.15};  ///< thesis: 240 of 1704 suction samples
  /// What the validation split deals out per part: "frame" (the thesis) or "recording" (whole
  /// scenes, so no scene is on both sides; perception::SplitUnit).
  std::string split_by{"frame"};
  int crop_size{156};
  int flip_copies{1};               ///< vertically flipped copies per training sample (thesis)
  double crop_jitter_px{0.0};       ///< training crops' centre offset from the label (SampleBuilderConfig)
  std::string architecture;         ///< FcnArchitecture text; empty = default
  int threads{2};
  std::string precision{"fp32"};    ///< fp32 | bf16 | auto (FcnTrainerConfig::precision)
};

/// Adds `train`: trains the suction or grasp FCN on a LabelMe dataset, as the thesis (3.2.2):
/// split per part, crops at the labels, vertical-flip augmentation, Adam, the epoch with the
/// lowest validation loss kept. Writes FILE (weights), FILE.json (metadata), losses.csv and
/// losses.png in FILE's folder. Fills `options` when parsed.
CLI::App* AddTrainCommand(CLI::App* parent, TrainOptions* options);

/// Runs the training: summary to `out`, progress (bar with loss and ETA) to `err`. Returns the
/// exit status (0); throws std::exception on runtime errors (bad data, unwritable output).
int RunTrain(const TrainOptions& options, std::ostream& out, std::ostream& err, bool err_is_terminal);

}  // namespace tracepick::apps
