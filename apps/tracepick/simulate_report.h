#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/apps/tracepick/policy_comparison.h"
#include "tracepick/diagrams/pick_metrics.h"
#include "tracepick/diagrams/pick_trial_record.h"
#include "tracepick/perception/depth_image.h"

namespace tracepick::apps {

// ---------------------------------------------------------------------------------------------
// report.html of `tracepick simulate`: one self-contained page that opens offline. No external
// CSS, JS or fonts; charts are inline SVG drawn here; images (and the diagram drawing) are
// data: URIs.
// ---------------------------------------------------------------------------------------------

/// One evaluated policy: its summary and its trials (for the cycle-time histogram and the list
/// of failed trials).
struct ReportRun {
  diagrams::PickSummary summary;
  std::vector<diagrams::PickTrialRecord> records;
};

/// One sampled trial's annotated depth image in the gallery.
struct ReportImage {
  std::filesystem::path png;  ///< a PNG on disk, embedded as base64
  std::string policy;
  std::int64_t trial{0};
  std::string part;
  std::string gripper;
  bool success{false};
  std::string cause;  ///< "ok" on success
};

/// The gallery entry of `record`, whose `image` is relative to the run's output folder `out_dir`.
/// Throws std::invalid_argument when the record has no image.
ReportImage ReportImageOf(const diagrams::PickTrialRecord& record, const std::filesystem::path& out_dir);

struct ReportInput {
  std::string title{"tracepick simulate"};
  std::string command_line;         ///< the command that produced the run, shown verbatim
  std::vector<ReportRun> runs;      ///< one or more policies, shown side by side in this order
  /// Paired comparisons of the runs (ComparePolicies), shown under the headline; may be empty.
  std::vector<PolicyComparison> comparisons;
  std::string diagram_svg;          ///< Graphviz SVG of the pick diagram; "" leaves it out
  std::vector<ReportImage> images;  ///< sampled trials; may be empty
};

/// Colours of the runs' bars, in run order (cycled past the sixth). The first is also the bar
/// colour of a single-policy report (the screenshot test looks for it).
inline constexpr std::array<const char*, 6> kReportColors = {"#2f6fb3", "#e07b28", "#3a9a5b",
                                                             "#8e5bb5", "#c4454d", "#5f6b7a"};

/// The HTML page. All text from the inputs (part names come from user YAML, causes, messages,
/// the command line) is HTML-escaped; the diagram SVG is embedded as an image, so nothing in it
/// can run or restyle the page. Throws std::invalid_argument for no runs or a diagram_svg that
/// is not SVG, std::runtime_error for an image file that cannot be read or is not a PNG.
std::string RenderPickReport(const ReportInput& input);

/// RenderPickReport written to `path` (usually DIR/report.html). Throws std::runtime_error
/// naming the path when it cannot be written.
void WritePickReport(const std::filesystem::path& path, const ReportInput& input);

// ---------------------------------------------------------------------------------------------
// Annotated depth images for the gallery.
// ---------------------------------------------------------------------------------------------

/// What is drawn over a trial's depth image. Pixels are (u, v) in the depth image.
struct DepthAnnotation {
  std::optional<Eigen::Vector2d> pen_pixel;        ///< white cross
  std::optional<Eigen::Vector2d> predicted_pixel;  ///< magenta circle (suction) or jaw bar
  /// Jaw grasps: the closing direction (cos, sin) in (u, v), rad. Given, the prediction is drawn
  /// as a jaw bar: the closing line of `jaw_width_px` with a short finger line across each end.
  std::optional<double> jaw_angle;
  double jaw_width_px{0.0};
  bool success{false};  ///< green border (success) or red (failure)
  std::string label;    ///< one line drawn top-left in the outcome colour (ASCII; others as '?')
  int scale{1};         ///< integer upscale of the output (nearest neighbour), 1..8
};

/// The outcome colours of the border, RGB.
inline constexpr std::array<int, 3> kSuccessRgb = {40, 167, 69};
inline constexpr std::array<int, 3> kFailureRgb = {214, 40, 40};

/// Writes `depth` as a colour PNG (valid depths through the Turbo colormap, near = warm, scaled
/// between the image's nearest and farthest valid depth; holes black) of scale x the depth
/// image's size, with `annotation` drawn on it and a border in the outcome colour. Creates the
/// parent folder. Throws std::invalid_argument for a pixel or angle that is not finite, a jaw
/// angle without a positive width, or a scale outside 1..8; std::runtime_error when the file
/// cannot be written.
void WriteAnnotatedDepthPng(const std::filesystem::path& path, const perception::DepthImage& depth,
                            const DepthAnnotation& annotation);

}  // namespace tracepick::apps
