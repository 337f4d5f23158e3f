#include "tracepick/apps/tracepick/evaluate_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tracepick/apps/tracepick/command_util.h"
#include "tracepick/apps/tracepick/progress_bar.h"
#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/perception/dataset/fcn_metrics.h"
#include "tracepick/perception/dataset/sample_builder.h"
#include "tracepick/perception/fcn/fcn_predictor.h"
#include "tracepick/perception/fcn/torch_runtime.h"
#include "tracepick/perception/proposers/analytic_grasp_proposer.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;
using namespace tracepick::perception;

constexpr int kOverlayScale = 3;

// The network input as a grey image, scaled up so the marks are readable.
cv::Mat OverlayBase(const FloatImage& input) {
  cv::Mat grey(static_cast<int>(input.rows()), static_cast<int>(input.cols()), CV_8UC1);
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u) grey.at<unsigned char>(v, u) = cv::saturate_cast<unsigned char>(input(v, u) * 255.0f);
  cv::Mat color, big;
  cv::cvtColor(grey, color, cv::COLOR_GRAY2BGR);
  cv::resize(color, big, {}, kOverlayScale, kOverlayScale, cv::INTER_NEAREST);
  return big;
}

cv::Point ToOverlay(const Eigen::Vector2d& uv) {
  // Pixel centres: crop pixel (u, v) covers [u - 0.5, u + 0.5).
  return {static_cast<int>(std::lround((uv.x() + 0.5) * kOverlayScale)),
          static_cast<int>(std::lround((uv.y() + 0.5) * kOverlayScale))};
}

void DrawRectangle(cv::Mat* image, const GraspRectangle& rect, const cv::Scalar& color) {
  std::vector<cv::Point> corners;
  for (const Eigen::Vector2d& c : rect.Corners()) corners.push_back(ToOverlay(c));
  cv::polylines(*image, corners, true, color, 2, cv::LINE_AA);
}

std::string FileName(const std::string& sample_name, const char* task) {
  std::string name = sample_name;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return name + "_" + task + ".png";
}

void Write(const fs::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

CLI::App* AddEvaluateCommand(CLI::App* parent, EvaluateOptions* o) {
  CLI::App* evaluate = parent->add_subcommand(
      "evaluate", "Score suction/grasp models on a LabelMe dataset (thesis table 5.1, GG-CNN grasp metric)");
  evaluate->add_option("--data", o->data, "Dataset folder (DIR/<part>/[<recording>/]{Color,Depth,Pose,Label})")
      ->type_name("DIR")
      ->required()
      ->check(CLI::ExistingDirectory);
  evaluate->add_option("--suction-model", o->suction_model,
                       "Suction model file (from `tracepick train`); without either model: both shipped ones")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  evaluate->add_option("--grasp-model", o->grasp_model, "Grasp model file (from `tracepick train`)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  evaluate->add_option("--out", o->out, "Result JSON; overlay PNGs go to overlays/ next to it")
      ->type_name("FILE.json")
      ->capture_default_str();
  evaluate->add_option("--overlays", o->overlays, "Overlay PNGs per task (0 = none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  evaluate->add_option("--threads", o->threads, "libtorch threads (0 = one per hardware thread)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  evaluate->add_option("--baseline", o->baseline,
                       "Score a baseline on the same samples instead of the networks: analytic (the pick "
                       "diagram's geometric proposer; needs camera.json)")
      ->check(CLI::IsMember({"analytic"}));
  evaluate->add_option("--precision", o->precision,
                       "Inference precision: fp32, bf16 (faster where the CPU has AVX-512 BF16), auto")
      ->capture_default_str()
      ->check(CLI::IsMember({"fp32", "bf16", "auto"}));
  return evaluate;
}

int RunEvaluate(const EvaluateOptions& o, std::ostream& out, std::ostream& err, bool err_is_terminal) {
  const bool analytic = o.baseline == "analytic";
  if (!o.baseline.empty() && !analytic) throw std::invalid_argument("evaluate: unknown baseline '" + o.baseline + "'");
  if (analytic && (!o.suction_model.empty() || !o.grasp_model.empty())) {
    throw std::invalid_argument("evaluate: --baseline scores the baseline instead of models; leave out --suction-model "
                                "and --grasp-model");
  }
  std::string suction_model = o.suction_model, grasp_model = o.grasp_model;
  if (!analytic && suction_model.empty() && grasp_model.empty()) {
    suction_model = motion::FindModelFile("fcn/suction.pt");
    grasp_model = motion::FindModelFile("fcn/grasp.pt");
    err << "evaluate: the shipped models " << suction_model << " and " << grasp_model << "\n";
  }
  SetTorchThreads(o.threads);
  FcnPredictorConfig predictor_config;
  predictor_config.precision = ParseFcnPrecision(o.precision);
  std::optional<FcnPredictor> predictor;
  if (!analytic) predictor = FcnPredictor::FromFiles(suction_model, grasp_model, predictor_config);
  const LoadedDataset dataset = LoadDataset(o.data, BadSamplePolicy::kSkipAndReport);
  for (const DatasetIssue& issue : dataset.skipped) err << "evaluate: skipped " << issue.file << ": " << issue.reason << "\n";

  // The baseline sees the crops the shipped networks see (their preprocessing is the default).
  SampleBuilderConfig builder;
  if (predictor) {
    builder.preprocess = predictor->config().preprocess;
    builder.grasp.max_width_px = predictor->config().grasp_max_width_px;
  }
  const bool score_suction = analytic || predictor->has_suction();
  const bool score_grasp = analytic || predictor->has_grasp();
  const fs::path out_path(o.out);
  const fs::path dir = out_path.has_parent_path() ? out_path.parent_path() : fs::path(".");
  const fs::path overlay_dir = dir / "overlays";
  EnsureDirectory(dir);
  if (o.overlays > 0) EnsureDirectory(overlay_dir);

  FcnEvaluation evaluation;
  int suction_overlays = 0, grasp_overlays = 0;
  ProgressBar::Options bar_options;
  bar_options.label = analytic ? "evaluate analytic" : "evaluate";
  bar_options.unit = "frames";
  bar_options.interactive = err_is_terminal;
  ProgressBar bar(err, static_cast<std::int64_t>(dataset.frames.size()), bar_options);
  std::int64_t done = 0;
  const cv::Scalar green(60, 200, 60), red(40, 40, 230);
  for (const DatasetFrame& frame : dataset.frames) {
    DepthImage depth(1, 1);
    try {
      depth = LoadFrameDepth(frame);
    } catch (const std::exception& e) {
      err << "evaluate: skipped " << frame.depth_path << ": " << e.what() << "\n";
      bar.Update(++done);
      continue;
    }
    if (analytic && !frame.intrinsics) {
      throw std::runtime_error("evaluate: --baseline analytic needs the camera intrinsics, but " + frame.Name() +
                               " has no camera.json in " + frame.recording_dir);
    }
    // The baseline's candidates for a crop: the proposer on the full image, the crop's centre as
    // the pen point (where the crop is centred for the networks).
    const auto propose = [&](const FcnSample& s) {
      const Eigen::Vector2d center = s.window.ToFull(Eigen::Vector2d::Constant(s.window.size / 2));  // CenteredAt's pixel
      return ProposeAnalyticGrasps(depth, *frame.intrinsics, center);
    };
    // The thesis's protocol (5.1): one crop per label, centred on it; the criterion asks
    // whether the best pixel of the prediction hits a label of that crop.
    if (score_suction) {
      for (const FcnSample& s : BuildTrainingSamples(frame, depth, FcnTask::kSuction, builder)) {
        std::optional<Eigen::Vector2d> uv;
        if (analytic) {
          const GraspCandidates c = propose(s);
          if (!c.suction.empty() && c.suction.front().found) {
            uv = s.window.ToCrop(Eigen::Vector2d(c.suction.front().u, c.suction.front().v));
          }
        } else {
          const FcnPrediction p = predictor->PredictCrop(s.input, CropWindow{0, 0, builder.preprocess.crop_size});
          uv = Eigen::Vector2d(p.suction.u, p.suction.v);
        }
        const bool success = uv && SuctionSuccess(*uv, s.suction_discs);  // no candidate: a miss
        evaluation.AddSuction(s.part, success);
        if (suction_overlays < o.overlays) {
          cv::Mat image = OverlayBase(s.input);
          for (const Eigen::Vector3d& d : s.suction_discs) {
            cv::circle(image, ToOverlay(d.head<2>()), static_cast<int>(std::lround(d.z() * kOverlayScale)), green, 2,
                       cv::LINE_AA);
          }
          if (uv) cv::drawMarker(image, ToOverlay(*uv), success ? green : red, cv::MARKER_CROSS, 18, 2);
          Write(overlay_dir / FileName(s.name, "suction"), image);
          ++suction_overlays;
        }
      }
    }
    if (score_grasp) {
      for (const FcnSample& s : BuildTrainingSamples(frame, depth, FcnTask::kGrasp, builder)) {
        std::optional<GraspRectangle> rect;
        if (analytic) {
          const GraspCandidates c = propose(s);
          if (!c.grasp.empty() && c.grasp.front().found) {
            const GraspCandidate& g = c.grasp.front();
            rect.emplace();
            rect->center = s.window.ToCrop(Eigen::Vector2d(g.u, g.v));
            rect->theta = g.theta;
            rect->width = g.width_px;
          }
        } else {
          const FcnPrediction p = predictor->PredictCrop(s.input, CropWindow{0, 0, builder.preprocess.crop_size});
          rect.emplace();
          rect->center = Eigen::Vector2d(p.grasp.u, p.grasp.v);
          rect->theta = p.grasp.theta;
          // Without a width channel: the labels' typical width is unknown, use GG-CNN's default.
          rect->width = p.grasp.width_px > 0.0 ? p.grasp.width_px : GraspDecodeConfig{}.default_width_px;
        }
        GraspOutcome outcome;  // no candidate: a miss
        if (rect) {
          rect->height = builder.grasp.jaw_height_px;
          outcome = EvaluateGrasp(*rect, s.grasps);
        }
        evaluation.AddGrasp(s.part, outcome);
        if (grasp_overlays < o.overlays) {
          cv::Mat image = OverlayBase(s.input);
          for (const GraspRectangle& g : s.grasps) DrawRectangle(&image, g, green);
          if (rect) {
            DrawRectangle(&image, *rect, outcome.success ? green : red);
            cv::drawMarker(image, ToOverlay(rect->center), outcome.position_success ? green : red, cv::MARKER_CROSS, 14,
                           2);
          }
          Write(overlay_dir / FileName(s.name, "grasp"), image);
          ++grasp_overlays;
        }
      }
    }
    bar.Update(++done);
  }
  bar.Finish();
  WriteTextFile(out_path, evaluation.ToJson());
  out << evaluation.ToTable();
  out << "evaluate: wrote " << out_path.string();
  if (suction_overlays + grasp_overlays > 0) {
    out << " and " << suction_overlays + grasp_overlays << " overlays in " << overlay_dir.string();
  }
  out << "\n";
  return 0;
}

}  // namespace tracepick::apps
