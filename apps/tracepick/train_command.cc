#include "tracepick/apps/tracepick/train_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tracepick/apps/tracepick/command_util.h"
#include "tracepick/apps/tracepick/progress_bar.h"
#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/perception/dataset/sample_builder.h"
#include "tracepick/perception/fcn/fcn_model_file.h"
#include "tracepick/perception/fcn/fcn_trainer.h"
#include "tracepick/perception/fcn/torch_runtime.h"
#include "tracepick/perception/labels/augmentation.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;
using namespace tracepick::perception;

std::string Fixed(double value, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// Train and validation loss per epoch on a log axis (like thesis fig. 5.1), best epoch marked.
void WriteLossPlot(const FcnTrainingResult& result, const std::string& title, const fs::path& path) {
  const int width = 900, height = 540, left = 90, right = 30, top = 50, bottom = 70;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto& e : result.epochs) {
    for (double l : {e.train_loss, e.validation_loss}) {
      if (l > 0.0 && std::isfinite(l)) lo = std::min(lo, l), hi = std::max(hi, l);
    }
  }
  if (!(hi > 0.0)) lo = 1e-3, hi = 1.0;
  double log_lo = std::floor(std::log10(lo)), log_hi = std::ceil(std::log10(hi));
  if (log_hi <= log_lo) log_hi = log_lo + 1.0;
  const int n = static_cast<int>(result.epochs.size());
  auto x_of = [&](double epoch) {
    return left + static_cast<int>(std::lround((epoch - 1.0) / std::max(1, n - 1) * (width - left - right)));
  };
  auto y_of = [&](double loss) {
    const double l = std::log10(std::max(loss, std::pow(10.0, log_lo)));
    return top + static_cast<int>(std::lround((log_hi - l) / (log_hi - log_lo) * (height - top - bottom)));
  };
  const cv::Scalar black(0, 0, 0), grey(210, 210, 210), blue(180, 90, 20), orange(20, 120, 240);
  for (double d = log_lo; d <= log_hi + 1e-9; d += 1.0) {
    const int y = y_of(std::pow(10.0, d));
    cv::line(image, {left, y}, {width - right, y}, grey, 1);
    cv::putText(image, "1e" + std::to_string(static_cast<int>(d)), {10, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
                cv::LINE_AA);
  }
  cv::rectangle(image, {left, top}, {width - right, height - bottom}, black, 1);
  const int step = std::max(1, n / 10);
  for (int e = 1; e <= n; e += step) {
    cv::putText(image, std::to_string(e), {x_of(e) - 6, height - bottom + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1,
                cv::LINE_AA);
  }
  std::vector<cv::Point> train, validation;
  for (const auto& e : result.epochs) {
    train.emplace_back(x_of(e.epoch), y_of(e.train_loss));
    validation.emplace_back(x_of(e.epoch), y_of(e.validation_loss));
  }
  cv::polylines(image, train, false, blue, 2, cv::LINE_AA);
  cv::polylines(image, validation, false, orange, 2, cv::LINE_AA);
  if (result.best_epoch > 0) {
    cv::circle(image, {x_of(result.best_epoch), y_of(result.best_validation_loss)}, 6, orange, 2, cv::LINE_AA);
  }
  cv::putText(image, title, {left, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  cv::putText(image, "epoch", {width / 2 - 20, height - 25}, cv::FONT_HERSHEY_SIMPLEX, 0.55, black, 1, cv::LINE_AA);
  cv::line(image, {width - 260, 25}, {width - 230, 25}, blue, 2);
  cv::putText(image, "train", {width - 225, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  cv::line(image, {width - 160, 25}, {width - 130, 25}, orange, 2);
  cv::putText(image, "validation", {width - 125, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

CLI::App* AddTrainCommand(CLI::App* parent, TrainOptions* o) {
  CLI::App* train = parent->add_subcommand(
      "train", "Train the suction or grasp FCN on a LabelMe dataset (writes FILE, FILE.json, losses.csv, losses.png)");
  train->add_option("--data", o->data, "Dataset folder (DIR/<part>/[<recording>/]{Color,Depth,Pose,Label})")
      ->type_name("DIR")
      ->required()
      ->check(CLI::ExistingDirectory);
  train->add_option("--model", o->model, "Which network")->type_name("suction|grasp")->required()->check(
      CLI::IsMember({"suction", "grasp"}));
  train->add_option("--epochs", o->epochs, "Epochs (thesis: 70)")->capture_default_str()->check(CLI::Range(1, 100000));
  train->add_option("--seed", o->seed, "Seed of the split, weights, shuffling and augmentation")->capture_default_str();
  train->add_option("--out", o->out, "Model file to write")->type_name("FILE")->required();
  train->add_option("--batch-size", o->batch_size, "Mini-batch size")->capture_default_str()->check(CLI::Range(1, 4096));
  train->add_option("--lr", o->learning_rate, "Adam learning rate")->capture_default_str()->check(
      CLI::PositiveNumber);
  train->add_option("--patience", o->patience, "Early stopping: epochs without a better validation loss (0 = off)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  train->add_option("--validation-fraction", o->validation_fraction, "Share of each part's frames for validation")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.9));
  train->add_option("--split-by", o->split_by,
                    "What the validation split deals out per part: frame (the thesis) or recording (whole scenes, "
                    "so views of one scene are never on both sides)")
      ->capture_default_str()
      ->check(CLI::IsMember({"frame", "recording"}));
  train->add_option("--crop-size", o->crop_size, "Crop side in px (thesis: 156)")->capture_default_str()->check(
      CLI::Range(8, 2048));
  train->add_option("--flip-copies", o->flip_copies, "Vertically flipped copies per training sample (thesis: 1)")
      ->capture_default_str()
      ->check(CLI::Range(0, 16));
  train->add_option("--crop-jitter", o->crop_jitter_px,
                    "Training crops: centre up to PX pixels off the label per axis, seeded (0 = on the label, "
                    "as the thesis; validation crops stay on the label)")
      ->type_name("PX")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  train->add_option("--architecture", o->architecture,
                    "Layers, e.g. c16k11,c16k5,p,c16k5,c16k5,p,c32k5d2,c32k5d4,u,c16k3,u,c16k3 (the default)")
      ->type_name("TEXT");
  train->add_option("--precision", o->precision,
                    "Training passes in float32, or mixed precision: convolutions and activations in bfloat16, "
                    "weights and loss in float32 (~1.4x faster on CPUs with AVX-512 BF16); auto = bf16 where "
                    "the CPU has it")
      ->capture_default_str()
      ->check(CLI::IsMember({"fp32", "bf16", "auto"}));
  train->add_option("--threads", o->threads, "libtorch threads (0 = one per hardware thread)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  return train;
}

int RunTrain(const TrainOptions& o, std::ostream& out, std::ostream& err, bool err_is_terminal) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SetTorchThreads(o.threads);
  const FcnTask task = ParseFcnTask(o.model);
  const FcnPrecision precision = ResolveFcnPrecision(ParseFcnPrecision(o.precision));
  const FcnArchitecture architecture =
      o.architecture.empty() ? FcnArchitecture::Default() : FcnArchitecture::Parse(o.architecture);

  const LoadedDataset dataset = LoadDataset(o.data, BadSamplePolicy::kSkipAndReport);
  for (const DatasetIssue& issue : dataset.skipped) err << "train: skipped " << issue.file << ": " << issue.reason << "\n";
  const DatasetSplit split =
      SplitDataset(dataset.frames, o.validation_fraction, 0.0, o.seed, ParseSplitUnit(o.split_by));

  SampleBuilderConfig builder;
  builder.preprocess.crop_size = o.crop_size;
  std::vector<DatasetIssue> skipped;
  SampleBuilderConfig jittered = builder;
  jittered.center_jitter_px = o.crop_jitter_px;
  jittered.jitter_seed = o.seed;
  std::vector<FcnSample> training = BuildDatasetSamples(split.train, task, jittered, &skipped);
  const std::vector<FcnSample> validation = BuildDatasetSamples(split.validation, task, builder, &skipped);
  for (const DatasetIssue& issue : skipped) err << "train: skipped " << issue.file << ": " << issue.reason << "\n";
  if (training.empty()) {
    throw std::runtime_error("dataset '" + o.data + "' gives no " + o.model + " training samples (" +
                             std::to_string(dataset.frames.size()) + " frames)");
  }
  const std::size_t labelled = training.size();
  if (o.flip_copies > 0) {
    AugmentationConfig flip;
    flip.flip_probability = 1.0;  // thesis 3.1.4: every sample and its vertical flip
    training = Augmenter(flip, o.seed).Expand(training, o.flip_copies);
  }
  out << "train: " << o.model << " model " << architecture.ToString() << "\n"
      << "train: " << split.train.size() << " training frames -> " << labelled << " samples (" << training.size()
      << " with flips), " << split.validation.size() << " validation frames -> " << validation.size()
      << " samples; crop " << o.crop_size << " px; " << TorchThreads() << " threads; "
      << FcnPrecisionName(precision) << "\n";

  FcnModel model(architecture, task, o.seed);
  FcnTrainerConfig config;
  config.epochs = o.epochs;
  config.batch_size = o.batch_size;
  config.learning_rate = o.learning_rate;
  config.seed = o.seed;
  config.early_stopping_patience = o.patience;
  config.precision = precision;

  // The bar: FormatProgress (shared with the Monte-Carlo demo) plus the running loss. On a
  // terminal it redraws in place; in a log it prints one line per epoch.
  double last_draw = -1.0;
  double last_val = std::numeric_limits<double>::quiet_NaN();
  auto line = [&](const FcnTrainingProgress& p) {
    std::string text = "train " + FormatProgress(p.samples_done, p.samples_total, p.elapsed_s, 30, "samples") +
                       "  epoch " + std::to_string(p.epoch) + "/" + std::to_string(p.epochs) + "  loss " +
                       Fixed(p.running_loss, "%.5f");
    if (std::isfinite(last_val)) text += "  val " + Fixed(last_val, "%.5f");
    return text;
  };
  FcnTrainingProgress latest;
  const auto on_progress = [&](const FcnTrainingProgress& p) {
    latest = p;
    if (err_is_terminal && (p.elapsed_s - last_draw >= 0.1 || p.samples_done == p.samples_total)) {
      err << "\r" << line(p) << "\033[K" << std::flush;
      last_draw = p.elapsed_s;
    }
  };
  const auto on_epoch = [&](const FcnEpochReport& e) {
    if (!validation.empty()) last_val = e.validation_loss;  // else it is the training loss
    if (!err_is_terminal) err << line(latest) << (e.best ? "  *best" : "") << "\n";
  };
  const FcnTrainingResult result = FcnTrainer(config).Train(&model, training, validation, on_progress, on_epoch);
  if (err_is_terminal) err << "\r" << line(latest) << "\033[K\n";

  const fs::path model_path(o.out);
  const fs::path dir = model_path.has_parent_path() ? model_path.parent_path() : fs::path(".");
  EnsureDirectory(dir);
  FcnModelMetadata metadata;
  metadata.preprocess = builder.preprocess;
  metadata.grasp_max_width_px = builder.grasp.max_width_px;
  metadata.training_data_hash = HashDatasetFiles(split.train);
  metadata.epochs = static_cast<int>(result.epochs.size());
  metadata.best_epoch = result.best_epoch;
  metadata.best_validation_loss = result.best_validation_loss;
  metadata.seed = o.seed;
  metadata.training_samples = static_cast<int>(training.size());
  metadata.validation_samples = static_cast<int>(validation.size());
  metadata.crop_jitter_px = o.crop_jitter_px;
  metadata.training_precision = FcnPrecisionName(precision);
  SaveFcnModel(model, metadata, model_path.string());
  WriteLossesCsv(result, task, (dir / "losses.csv").string());
  WriteLossPlot(result, o.model + " model: MSE loss per epoch (best epoch " + std::to_string(result.best_epoch) + ")",
                dir / "losses.png");

  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  out << "train: best epoch " << result.best_epoch << " of " << result.epochs.size()
      << (result.stopped_early ? " (stopped early)" : "") << ", validation loss "
      << Fixed(result.best_validation_loss, "%.6f") << (validation.empty() ? " (no validation data: training loss)" : "")
      << "\n"
      << "train: wrote " << model_path.string() << ", " << FcnMetadataPath(model_path.string()) << ", "
      << (dir / "losses.csv").string() << ", " << (dir / "losses.png").string() << " in " << FormatDuration(seconds)
      << "\n";
  return 0;
}

}  // namespace tracepick::apps
