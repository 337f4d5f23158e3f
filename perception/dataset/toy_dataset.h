#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tracepick::perception {

/// A small generated dataset in the thesis layout (dataset.h) for tests, examples and the
/// README: synthetic depth scenes seen straight down by a pinhole camera, a table plane with
/// boxes (random size, yaw about the vertical) and upright cylinders on it, rendered exactly
/// (ray casting), with correct labels:
/// - suction: the centre of each object's flat top face, with the group by the top's inscribed
///   radius r in px: suctionL for r >= 20, suctionM for r >= 12, else suctionS (with the thesis
///   disc diameters every disc then lies on the flat top);
/// - grasp: graspO, a line between the two contact points across the object at its centre
///   (boxes: across the shorter side, at the box edges; cylinders: a diameter, random angle).
/// Parts: "box" and "cylinder", one part per recording (DIR/<part>/rec_00/...), so per-part
/// tables work. Depth is 16-bit mm PNG (optionally with Gaussian noise and random holes), color
/// is a shaded height map, the pose file is the flange pose X_RE of a camera looking straight
/// down from camera_height_m above a table at z = 0 of R (toy convention: camera frame = flange
/// frame, X_EC = I), and camera.json holds the intrinsics. Boxes are 4-12 cm, cylinders 4-8 cm
/// across, 2-6 cm high.
struct ToyDatasetConfig {
  int frames_per_part{6};
  int width{320};
  int height{240};
  double fx_px{300.0};             ///< fx = fy; principal point at the image centre
  double camera_height_m{0.5};     ///< camera above the table
  int objects_per_frame{2};        ///< objects of the recording's part per frame (non-overlapping)
  double depth_noise_sigma_m{0.0}; ///< Gaussian depth noise
  double hole_fraction{0.0};       ///< fraction of pixels set to 0 (invalid)
  std::vector<std::string> parts{"box", "cylinder"};
  std::uint64_t seed{1};

  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

struct ToyDatasetSummary {
  int frames{0};
  int suction_labels{0};
  int grasp_labels{0};
};

/// Writes the dataset into `dir` (created if needed; existing files of the same names are
/// overwritten). Deterministic for a given config. Throws std::runtime_error naming a file that
/// cannot be written, or when no object fits the image.
ToyDatasetSummary WriteToyDataset(const std::string& dir, const ToyDatasetConfig& config);

}  // namespace tracepick::perception
