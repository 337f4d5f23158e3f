#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/color_image.h"
#include "tracepick/perception/dataset/labelme.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/rendering/depth_noise.h"
#include "tracepick/plants/rendering/depth_renderer.h"
#include "tracepick/plants/synthetic/dome_poses.h"
#include "tracepick/plants/synthetic/grasp_labels.h"
#include "tracepick/plants/synthetic/suction_labels.h"

namespace tracepick::synthetic {

/// What `tracepick dataset generate` writes: per part and scene one recording
/// DIR/<part>/scene_NNN/ in the thesis layout (perception/dataset/dataset.h) with one frame per
/// dome view. Scenes are single parts dropped on the table (bullet::GenerateTableScene) with
/// seeded random orientations; the dome is centred on the resting part. Optionally also clutter:
/// `bin_scenes` recordings DIR/bin/scene_NNN/ of `bin_parts` parts of the mix dropped into the bin
/// (bullet::GenerateBinScene), labelled on every part, seen from `bin_dome` (centred on the bin
/// floor); the bin is rendered, so it occludes labels too.
struct GeneratorOptions {
  std::string out;
  std::uint64_t seed{1};
  int scenes{2};                 ///< per part, >= 1
  int views{12};                 ///< per scene, >= 1: the first `views` dome poses (see DomeFor)
  std::vector<std::string> parts;  ///< catalogue names; empty = all
  perception::CameraIntrinsics intrinsics{perception::CameraIntrinsics::RealSenseD435iDepth640x480()};
  DomeParams dome;               ///< centre is replaced by each scene's part position
  bool noise{false};             ///< RealSense depth noise (rendering::DepthNoiseParams) on the saved depth
  Eigen::Vector2d table_xy{0.35, 0.55};  ///< m, where parts are dropped (R = W)
  int bin_scenes{0};             ///< >= 0 recordings of mixed bins
  int bin_parts{6};              ///< parts per bin scene, >= 1
  /// The bin's dome: high enough to see the whole 600 x 400 mm bin with the D435 field of view.
  DomeParams bin_dome{0.65, 0.65, 0.65, Eigen::Vector3d::Zero(), 10.0 * M_PI / 180.0, 30.0 * M_PI / 180.0, 3, 0.0, 2.0 * M_PI, 8};
  SuctionLabelParams suction;
  ProjectionParams projection;
  /// Antipodal parallel-jaw (graspO) labels, computed once per part like the suction labels and
  /// reprojected per view with the finger clearance test (grasp_labels.h); off when
  /// grasp_projection.max_grasps == 0.
  GraspLabelParams grasp;
  GraspProjectionParams grasp_projection;
  /// Which dome poses X_WC (W = R) a camera can take: empty = every one (a free camera, the
  /// default); else only those it returns true for, e.g. an eye-in-hand camera the robot must
  /// carry there (collision-free IK). A refused view writes no frame and is listed in problems
  /// ("<part>/scene_NNN view K: <why>") and counted in GeneratorSummary::views_unreachable.
  std::function<bool(const Eigen::Isometry3d& X_WC, std::string* why)> camera_reachable;

  /// Throws std::invalid_argument naming the field: empty out, scenes / views < 1, bin_scenes < 0,
  /// bin_parts < 1, invalid dome, suction or grasp params.
  void Validate() const;
};

/// The dome of one scene: `dome` (options.dome or options.bin_dome) with its zenith / azimuth steps chosen so that at least
/// `views` poses exist (zenith steps ~ sqrt(views / 3)), centred on `centre`; the first `views`.
std::vector<Eigen::Isometry3d> DomeFor(const GeneratorOptions& options, const Eigen::Vector3d& centre);
std::vector<Eigen::Isometry3d> DomeFor(const DomeParams& dome, int views, const Eigen::Vector3d& centre);

/// One rendered, labelled view (nothing written).
struct LabeledFrame {
  perception::DepthImage depth{1, 1};  ///< as saved (noisy when options.noise)
  perception::ColorImage color{1, 1};
  perception::LabelMeFile labels;
};

/// A table with one or more parts, rendered and labelled at camera poses (the part of the
/// generator the benchmark measures). Meshes: the table (label -1), the bin when `with_bin`
/// (label -2, at config.bin.X_RB), then the parts with their ids.
class SceneLabeler {
 public:
  struct Part {
    std::int32_t id;
    Eigen::Isometry3d X_WP;
    const PartSuctionLabels* labels;  ///< not owned, must outlive the labeler
    const parts::PartType* type;
    const PartGraspLabels* grasps{nullptr};  ///< not owned; null: no grasp labels for this part
  };
  /// `jaw` and `grasp_projection` are used for the parts that have grasp labels.
  SceneLabeler(const bullet::CellConfig& config, std::vector<Part> parts, bool with_bin = false,
               const GraspLabelParams& jaw = {}, const GraspProjectionParams& grasp_projection = {});
  /// Renders at X_WC, labels visible suction points (and free antipodal grasps of the parts that
  /// have grasp labels), writes the frame's LabelMe (imagePath from `id`). `noise_seed` seeds the
  /// depth noise when `noise` is set.
  LabeledFrame Label(const Eigen::Isometry3d& X_WC, const perception::CameraIntrinsics& K, const std::string& id,
                     bool noise, std::uint64_t noise_seed, const ProjectionParams& projection) const;

 private:
  std::vector<Part> parts_;
  GraspLabelParams jaw_;
  GraspProjectionParams grasp_projection_;
  rendering::DepthRenderer renderer_;
  std::vector<Eigen::Isometry3d> poses_;
};

struct GeneratorSummary {
  int frames_written{0};
  int frames_skipped{0};  ///< label file already there (resumed)
  int views_unreachable{0};  ///< dome poses GeneratorOptions::camera_reachable refused
  int scenes{0};
  std::map<std::string, int> suction_labels;  ///< written shapes per "part/suctionL" etc. (and "part/graspO")
  std::vector<std::string> problems;         ///< per part / scene, e.g. "motor: no suctionS point"
};

/// Generates the dataset. Deterministic for the options (seed); frames whose Label/NNNN_image.json
/// exists are skipped (resume), so the label file is written last. A part that fails (no
/// suctionable point for a pad, a scene that cannot be generated) is listed in problems and the
/// rest goes on. `progress(done, total)` is called after every frame. Throws
/// std::invalid_argument for invalid options or an unknown part name, std::runtime_error when
/// the output cannot be written.
GeneratorSummary GenerateDataset(const parts::PartCatalogue& catalogue, const GeneratorOptions& options,
                                 const std::function<void(int, int)>& progress = {});

}  // namespace tracepick::synthetic
