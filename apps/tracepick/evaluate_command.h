#pragma once

#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

struct EvaluateOptions {
  std::string data;           ///< dataset root
  std::string suction_model;  ///< model file (fcn_model_file.h); both empty = the shipped models
  std::string grasp_model;
  std::string precision{"fp32"};  ///< FcnPrecision name: fp32 | bf16 | auto
  std::string out{"out/evaluate/evaluation.json"};
  int overlays{20};           ///< overlay PNGs per task (0 = none)
  int threads{2};
  /// "analytic": score perception::ProposeAnalyticGrasps (the geometric baseline of the pick
  /// diagram) on the same samples instead of the networks; "" = the networks.
  std::string baseline;
};

/// Adds `evaluate`: scores trained models on a LabelMe dataset with the thesis criterion
/// (suction: the best pixel inside a labelled disc, table 5.1) and GG-CNN's (grasp: angle
/// within 30 deg and rectangle IoU > 0.25; position-only: centre inside a labelled rectangle).
/// Writes FILE.json ({"samples", "suction_success_rate", "grasp_success_rate",
/// "grasp_position_success_rate", "per_part": {part: {"samples", "suction_success_rate",
/// "grasp_success_rate", ...}}}) and overlay PNGs in FILE's folder (overlays/). With
/// `--baseline analytic` the same samples score the analytic proposer instead: run on the
/// frame's full depth image with the crop's centre as the pen point (the networks see the crop
/// centred there), its best suction and jaw candidates are mapped into crop pixels and judged by
/// the same criteria; the frames need their camera.json intrinsics.
CLI::App* AddEvaluateCommand(CLI::App* parent, EvaluateOptions* options);

/// Runs it: the per-part table to `out`, progress to `err`. Without a model file it scores the
/// shipped models (models/fcn/). Returns 0; throws std::exception on runtime errors (bad model or
/// data files, bad precision, unwritable output).
int RunEvaluate(const EvaluateOptions& options, std::ostream& out, std::ostream& err, bool err_is_terminal);

}  // namespace tracepick::apps
