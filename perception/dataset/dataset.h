#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/dataset/labelme.h"
#include "tracepick/perception/depth_image.h"

namespace tracepick::perception {

/// The thesis's dataset layout (3.1.1-3.1.3): each step of a dome-trajectory recording stores a
/// color image, a depth image and the flange pose, and LabelMe labels point back at the color
/// image with "..\\Color\\NNNN_image.png" (fig. 3.4). tracepick writes and reads:
///
///   DIR/<part>/[<recording>/]            one folder per recording; <part> names the part for
///     Color/NNNN_image.png                 the per-part tables (thesis table 5.1)
///     Depth/NNNN_depth.png               16-bit mm PNG (Z16), registered to the color image
///                                          (same size and pixels, as RealSense "align to color");
///                                          or NNNN_depth.npy (float32 metres)
///     Pose/NNNN_pose.txt                 X_RE, the flange pose E in the robot base R (m): a 4x4
///                                          homogeneous matrix, 4 lines of 4 numbers (row-major)
///     Label/NNNN_image.json              LabelMe (labelme.h), imagePath ..\Color\NNNN_image.png
///     camera.json                        optional (tracepick extension; the thesis did not store
///                                          it): {"width","height","fx","fy","cx","cy"} of the
///                                          (color-registered) depth image
///
/// A recording is any folder that has a Label/ subfolder; its part is the first folder below
/// DIR on its path (DIR/<part>/Label or DIR/<part>/<recording>/Label), or DIR's own name when
/// DIR itself is the recording. Frames are found from the Label/*.json files (a frame without
/// labels is not a sample); the depth and pose files are found by the NNNN prefix (the part of
/// the JSON stem before "_image", or the whole stem).
struct DatasetFrame {
  std::string part;
  std::string recording_dir;  ///< the folder holding Color/, Depth/, Pose/, Label/
  std::string id;             ///< "NNNN"
  std::string label_path;
  std::string color_path;     ///< imagePath resolved
  std::string depth_path;
  std::string pose_path;      ///< empty when the frame has no pose file (the pose is optional)
  LabelMeFile labels;
  std::optional<Eigen::Isometry3d> X_RE;
  std::optional<CameraIntrinsics> intrinsics;  ///< from camera.json when present

  /// "<part>/<recording>/NNNN", for reports.
  std::string Name() const;
};

/// A file the loader refused, and why (the exception message, which names file and field).
struct DatasetIssue {
  std::string file;
  std::string reason;
};

enum class BadSamplePolicy {
  kThrow,          ///< the first bad file throws (std::runtime_error naming file and field)
  kSkipAndReport,  ///< bad frames are left out and listed in LoadedDataset::skipped
};

struct LoadedDataset {
  std::string root;
  std::vector<DatasetFrame> frames;   ///< sorted by part, recording, id
  std::vector<DatasetIssue> skipped;  ///< empty with kThrow
};

/// Scans `root` as documented above. Per frame it parses and validates the LabelMe file, checks
/// that the color image exists, finds the depth file (required) and checks that its image size
/// (read from the PNG / NPY header) equals imageWidth x imageHeight, and parses the pose file
/// when present. Throws std::runtime_error (whatever the policy) when `root` is not a folder or
/// holds no recording. Depth pixels are not loaded here (use LoadFrameDepth), so a big dataset
/// stays cheap to scan.
LoadedDataset LoadDataset(const std::string& root,
                          BadSamplePolicy policy = BadSamplePolicy::kSkipAndReport);

/// Reads the frame's depth image (PNG or NPY by extension); throws naming the file.
DepthImage LoadFrameDepth(const DatasetFrame& frame);

/// Reads / writes a Pose/NNNN_pose.txt file (4 rows of 4 numbers; the last row must be 0 0 0 1
/// and the rotation orthonormal to 1e-6, or std::runtime_error names file and row).
Eigen::Isometry3d ReadPoseFile(const std::string& path);
void WritePoseFile(const Eigen::Isometry3d& X_RE, const std::string& path);

/// Reads / writes camera.json.
CameraIntrinsics ReadCameraFile(const std::string& path);
void WriteCameraFile(const CameraIntrinsics& intrinsics, const std::string& path);

/// Paths of frame `id` ("0000") in a recording folder, as the layout above names them.
struct DatasetPaths {
  static std::string Color(const std::string& recording_dir, const std::string& id);
  static std::string DepthPng(const std::string& recording_dir, const std::string& id);
  static std::string Pose(const std::string& recording_dir, const std::string& id);
  static std::string Label(const std::string& recording_dir, const std::string& id);
  static std::string Camera(const std::string& recording_dir);
  /// The imagePath a label file in Label/ writes: "..\\Color\\<id>_image.png" (as fig. 3.4).
  static std::string LabelImagePath(const std::string& id);
};

/// What SplitDataset shuffles and deals out: single frames (the thesis), or whole recordings, so
/// that the views of one scene (a generated dataset's `scene_NNN`) never land on both sides of
/// the split: neighbouring views of one scene are nearly the same image, and a validation or test
/// frame whose scene was trained on measures memory, not generalisation.
enum class SplitUnit { kFrame, kRecording };

/// Train / validation / test split like thesis table 3.1: per part, the units (frames or
/// recordings) are shuffled with `seed` and the first round(fraction * n) go to validation, the
/// next to test, the rest to training. With kRecording a part with one recording goes to
/// training whole. Deterministic for a given dataset and seed. Throws std::invalid_argument for
/// fractions outside [0, 1] or summing above 1.
struct DatasetSplit {
  std::vector<DatasetFrame> train, validation, test;
};
DatasetSplit SplitDataset(const std::vector<DatasetFrame>& frames, double validation_fraction,
                          double test_fraction, std::uint64_t seed, SplitUnit unit = SplitUnit::kFrame);
/// "frame" | "recording"; throws std::invalid_argument naming the text otherwise.
SplitUnit ParseSplitUnit(const std::string& text);

/// A 64-bit FNV-1a hash (16 hex digits) over every frame's label and depth file contents, in
/// frame order: models record it so one can tell which data they were trained on.
std::string HashDatasetFiles(const std::vector<DatasetFrame>& frames);

}  // namespace tracepick::perception
