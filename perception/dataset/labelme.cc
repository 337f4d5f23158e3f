#include "tracepick/perception/dataset/labelme.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tracepick::perception {
namespace {

using nlohmann::json;

constexpr LabelKind kAllKinds[] = {LabelKind::kSuctionL, LabelKind::kSuctionM,
                                   LabelKind::kSuctionS, LabelKind::kGraspI, LabelKind::kGraspO};

[[noreturn]] void Fail(const std::string& path, const std::string& field,
                       const std::string& what) {
  throw std::runtime_error(path + ": " + field + ": " + what);
}

std::string KnownLabels() {
  std::string s;
  for (LabelKind k : kAllKinds) s += std::string(s.empty() ? "" : ", ") + LabelKindName(k);
  return s;
}

const json& Require(const json& obj, const char* key, const std::string& path,
                    const std::string& field) {
  const auto it = obj.find(key);
  if (it == obj.end()) Fail(path, field, "missing");
  return *it;
}

std::string CompactFlags(const json& j, const std::string& path, const std::string& field) {
  if (!j.is_object()) Fail(path, field, "must be an object, got " + j.dump());
  return j.dump();
}

// Checks what both reading and writing must guarantee; `path` names the file in messages.
void Validate(const LabelMeFile& f, const std::string& path) {
  if (f.image_width < 1) Fail(path, "imageWidth", std::to_string(f.image_width) + " must be >= 1");
  if (f.image_height < 1) {
    Fail(path, "imageHeight", std::to_string(f.image_height) + " must be >= 1");
  }
  if (f.image_path.empty()) Fail(path, "imagePath", "must not be empty");
  for (size_t i = 0; i < f.shapes.size(); ++i) {
    const LabelMeShape& s = f.shapes[i];
    const std::string field = "shapes[" + std::to_string(i) + "]";
    const size_t want = IsSuctionLabel(s.label) ? 1 : 2;
    if (s.points.size() != want) {
      Fail(path, field + ".points",
           std::string("label '") + LabelKindName(s.label) + "' (" + ShapeTypeFor(s.label) +
               ") needs " + std::to_string(want) + " point(s), got " +
               std::to_string(s.points.size()));
    }
    for (size_t k = 0; k < s.points.size(); ++k) {
      const Eigen::Vector2d& p = s.points[k];
      const std::string pf = field + ".points[" + std::to_string(k) + "]";
      std::ostringstream os;
      os.precision(10);
      if (!p.allFinite()) {
        os << "point (" << p.x() << ", " << p.y() << ") is not finite";
        Fail(path, pf, os.str());
      }
      if (p.x() < 0.0 || p.y() < 0.0 || p.x() > f.image_width || p.y() > f.image_height) {
        os << "point (" << p.x() << ", " << p.y() << ") lies outside the " << f.image_width
           << " x " << f.image_height << " image";
        Fail(path, pf, os.str());
      }
    }
    if (want == 2 && s.points[0] == s.points[1]) {
      Fail(path, field + ".points", "a grasp line needs two distinct contact points");
    }
    try {
      if (!json::parse(s.flags_json).is_object()) Fail(path, field + ".flags", "must be an object");
    } catch (const json::exception& e) {
      Fail(path, field + ".flags", std::string("not valid JSON: ") + e.what());
    }
  }
  try {
    if (!json::parse(f.flags_json).is_object()) Fail(path, "flags", "must be an object");
  } catch (const json::exception& e) {
    Fail(path, "flags", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace

const char* LabelKindName(LabelKind kind) {
  switch (kind) {
    case LabelKind::kSuctionL: return "suctionL";
    case LabelKind::kSuctionM: return "suctionM";
    case LabelKind::kSuctionS: return "suctionS";
    case LabelKind::kGraspI: return "graspI";
    case LabelKind::kGraspO: return "graspO";
  }
  return "?";
}

LabelKind ParseLabelKind(const std::string& name) {
  for (LabelKind k : kAllKinds) {
    if (name == LabelKindName(k)) return k;
  }
  throw std::invalid_argument("unknown label '" + name + "' (known: " + KnownLabels() + ")");
}

bool IsSuctionLabel(LabelKind kind) {
  return kind == LabelKind::kSuctionL || kind == LabelKind::kSuctionM ||
         kind == LabelKind::kSuctionS;
}

const char* ShapeTypeFor(LabelKind kind) { return IsSuctionLabel(kind) ? "point" : "line"; }

bool LabelMeShape::operator==(const LabelMeShape& o) const {
  return label == o.label && points == o.points && group_id == o.group_id &&
         json::parse(flags_json) == json::parse(o.flags_json);
}

bool LabelMeFile::operator==(const LabelMeFile& o) const {
  return version == o.version && json::parse(flags_json) == json::parse(o.flags_json) &&
         shapes == o.shapes && image_path == o.image_path && image_height == o.image_height &&
         image_width == o.image_width;
}

std::vector<LabelMeShape> LabelMeFile::SuctionShapes() const {
  std::vector<LabelMeShape> out;
  for (const auto& s : shapes) if (IsSuctionLabel(s.label)) out.push_back(s);
  return out;
}

std::vector<LabelMeShape> LabelMeFile::GraspShapes() const {
  std::vector<LabelMeShape> out;
  for (const auto& s : shapes) if (!IsSuctionLabel(s.label)) out.push_back(s);
  return out;
}

LabelMeFile ReadLabelMe(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "file", "cannot open (missing or unreadable)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    Fail(path, "JSON", std::string("malformed: ") + e.what());
  }
  if (!j.is_object()) Fail(path, "JSON", "top level must be an object");
  LabelMeFile f;
  try {
    const json& version = Require(j, "version", path, "version");
    if (!version.is_string()) Fail(path, "version", "must be a string, got " + version.dump());
    f.version = version.get<std::string>();
    f.flags_json = j.contains("flags") ? CompactFlags(j["flags"], path, "flags") : "{}";

    const json& image_path = Require(j, "imagePath", path, "imagePath");
    if (!image_path.is_string()) Fail(path, "imagePath", "must be a string");
    f.image_path = image_path.get<std::string>();
    if (j.contains("imageData") && !j["imageData"].is_null()) {
      Fail(path, "imageData", "must be null (embedded images are not supported)");
    }
    for (const char* key : {"imageHeight", "imageWidth"}) {
      const json& v = Require(j, key, path, key);
      if (!v.is_number_integer()) Fail(path, key, "must be an integer, got " + v.dump());
      (std::string(key) == "imageHeight" ? f.image_height : f.image_width) = v.get<int>();
    }

    const json& shapes = Require(j, "shapes", path, "shapes");
    if (!shapes.is_array()) Fail(path, "shapes", "must be an array");
    for (size_t i = 0; i < shapes.size(); ++i) {
      const json& s = shapes[i];
      const std::string field = "shapes[" + std::to_string(i) + "]";
      if (!s.is_object()) Fail(path, field, "must be an object");
      LabelMeShape shape;
      const json& label = Require(s, "label", path, field + ".label");
      if (!label.is_string()) Fail(path, field + ".label", "must be a string");
      try {
        shape.label = ParseLabelKind(label.get<std::string>());
      } catch (const std::invalid_argument& e) {
        Fail(path, field + ".label", e.what());
      }
      const json& type = Require(s, "shape_type", path, field + ".shape_type");
      if (!type.is_string() || type.get<std::string>() != ShapeTypeFor(shape.label)) {
        Fail(path, field + ".shape_type",
             std::string("label '") + LabelKindName(shape.label) + "' must be a '" +
                 ShapeTypeFor(shape.label) + "', got " + type.dump());
      }
      const json& points = Require(s, "points", path, field + ".points");
      if (!points.is_array()) Fail(path, field + ".points", "must be an array");
      for (size_t k = 0; k < points.size(); ++k) {
        const json& p = points[k];
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
          Fail(path, field + ".points[" + std::to_string(k) + "]",
               "must be [x, y] numbers, got " + p.dump());
        }
        shape.points.emplace_back(p[0].get<double>(), p[1].get<double>());
      }
      if (s.contains("group_id") && !s["group_id"].is_null()) {
        if (!s["group_id"].is_number_integer()) {
          Fail(path, field + ".group_id", "must be an integer or null");
        }
        shape.group_id = s["group_id"].get<int>();
      }
      shape.flags_json = s.contains("flags") && !s["flags"].is_null()
                             ? CompactFlags(s["flags"], path, field + ".flags")
                             : "{}";
      f.shapes.push_back(std::move(shape));
    }
  } catch (const json::exception& e) {
    Fail(path, "JSON", e.what());
  }
  Validate(f, path);
  return f;
}

void WriteLabelMe(const LabelMeFile& f, const std::string& path) {
  Validate(f, path);
  // ordered_json keeps the key order of thesis fig. 3.4 (json sorts keys).
  using ojson = nlohmann::ordered_json;
  ojson j = ojson::object();
  j["version"] = f.version;
  j["flags"] = ojson::parse(f.flags_json);
  ojson shapes = ojson::array();
  for (const LabelMeShape& s : f.shapes) {
    ojson js = ojson::object();
    js["label"] = LabelKindName(s.label);
    ojson pts = ojson::array();
    for (const auto& p : s.points) pts.push_back(ojson::array({p.x(), p.y()}));
    js["points"] = pts;
    js["group_id"] = s.group_id ? ojson(*s.group_id) : ojson(nullptr);
    js["shape_type"] = ShapeTypeFor(s.label);
    js["flags"] = ojson::parse(s.flags_json);
    shapes.push_back(std::move(js));
  }
  j["shapes"] = std::move(shapes);
  j["imagePath"] = f.image_path;
  j["imageData"] = nullptr;
  j["imageHeight"] = f.image_height;
  j["imageWidth"] = f.image_width;
  std::ofstream out(path, std::ios::trunc);
  if (!out) Fail(path, "file", "cannot open for writing");
  out << j.dump(2) << "\n";
  if (!out) Fail(path, "file", "write failed");
}

std::string ResolveLabelMeImagePath(const std::string& json_path, const LabelMeFile& file) {
  std::string rel = file.image_path;
  for (char& c : rel) {
    if (c == '\\') c = '/';
  }
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(json_path).parent_path() / p).lexically_normal().string();
}

void CheckLabelMeImage(const std::string& json_path, const LabelMeFile& file) {
  const std::string image = ResolveLabelMeImagePath(json_path, file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(image, ec)) {
    Fail(json_path, "imagePath", "image '" + image + "' (from '" + file.image_path +
                                     "') does not exist");
  }
}

}  // namespace tracepick::perception
