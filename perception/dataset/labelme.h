#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tracepick::perception {

/// The label groups of the thesis (3.1.3): vacuum pads large / medium / small, labelled as a
/// LabelMe `point`, and parallel-jaw inside / outside gripping, labelled as a `line` between the
/// two contact points.
enum class LabelKind { kSuctionL, kSuctionM, kSuctionS, kGraspI, kGraspO };

/// "suctionL", "suctionM", "suctionS", "graspI", "graspO".
const char* LabelKindName(LabelKind kind);
/// Throws std::invalid_argument naming `name` and the known labels.
LabelKind ParseLabelKind(const std::string& name);
bool IsSuctionLabel(LabelKind kind);
/// The LabelMe shape_type a label must have: "point" (suction) or "line" (grasp).
const char* ShapeTypeFor(LabelKind kind);

/// One LabelMe shape. Points are image coordinates (x right, y down) read as tracepick pixel
/// coordinates (u, v) directly, as the thesis did (LabelMe's Qt canvas puts pixel centres at
/// +0.5; the half-pixel difference is well below label accuracy).
struct LabelMeShape {
  LabelKind label{LabelKind::kSuctionL};
  std::vector<Eigen::Vector2d> points;  ///< 1 for a point, 2 for a line
  std::optional<int> group_id;          ///< null in JSON when absent
  std::string flags_json{"{}"};         ///< the shape's `flags` object, kept verbatim (compact JSON)

  bool operator==(const LabelMeShape& o) const;
};

/// A LabelMe annotation file exactly as thesis fig. 3.4:
///   {"version": "4.5.10", "flags": {}, "shapes": [{"label", "points", "group_id",
///    "shape_type", "flags"}, ...], "imagePath": "..\\Color\\0000_image.png",
///    "imageData": null, "imageHeight": 720, "imageWidth": 1280}
/// imagePath is relative to the JSON file's folder; LabelMe on Windows writes backslashes, both
/// separators are accepted and written back as given.
struct LabelMeFile {
  std::string version{"4.5.10"};
  std::string flags_json{"{}"};  ///< file-level `flags`, verbatim compact JSON
  std::vector<LabelMeShape> shapes;
  std::string image_path;
  int image_height{0};
  int image_width{0};

  bool operator==(const LabelMeFile& o) const;
  /// Shapes of the suction groups / the grasp groups, in file order.
  std::vector<LabelMeShape> SuctionShapes() const;
  std::vector<LabelMeShape> GraspShapes() const;
};

/// Parses and validates a LabelMe file. Throws std::runtime_error whose message starts with the
/// file path and names the field, e.g. "labels/0000_image.json: shapes[2].label: unknown label
/// 'suctionXL' (known: ...)". Rejected: unreadable file, malformed JSON, missing or mistyped
/// fields, unknown labels, a shape_type that does not fit the label (suction = point with 1
/// point, grasp = line with 2 distinct points), a non-finite point, a point outside the image
/// (x in [0, imageWidth], y in [0, imageHeight], LabelMe's canvas bounds), image size < 1.
/// imageData must be null (embedded images are not supported). Does not look for the image file
/// (see CheckLabelMeImage).
LabelMeFile ReadLabelMe(const std::string& path);

/// Writes `file` in the layout above (2-space indent like LabelMe). Validates first, with the
/// same messages as ReadLabelMe (naming `path`). Throws std::runtime_error if the file cannot be
/// written.
void WriteLabelMe(const LabelMeFile& file, const std::string& path);

/// The image the file refers to: imagePath resolved against the folder of `json_path`, with
/// backslashes turned into '/'.
std::string ResolveLabelMeImagePath(const std::string& json_path, const LabelMeFile& file);
/// Throws std::runtime_error "<json_path>: imagePath: image '<resolved>' does not exist" when the
/// referenced image file is missing.
void CheckLabelMeImage(const std::string& json_path, const LabelMeFile& file);

}  // namespace tracepick::perception
