#include "tracepick/perception/dataset/dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "tracepick/common/fnv1a_hash.h"
#include "tracepick/perception/image_io.h"

namespace tracepick::perception {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

// "0000_image" -> "0000"; a stem without "_image" is its own id.
std::string FrameId(const std::string& stem) {
  const auto k = stem.rfind("_image");
  return k == std::string::npos || k == 0 ? stem : stem.substr(0, k);
}

std::string Join(const std::string& dir, const std::string& a, const std::string& b) {
  return (fs::path(dir) / a / b).string();
}

DatasetFrame LoadFrame(const std::string& recording_dir, const std::string& part,
                       const std::string& label_path) {
  DatasetFrame f;
  f.part = part;
  f.recording_dir = recording_dir;
  f.id = FrameId(fs::path(label_path).stem().string());
  f.label_path = label_path;
  f.labels = ReadLabelMe(label_path);
  CheckLabelMeImage(label_path, f.labels);
  f.color_path = ResolveLabelMeImagePath(label_path, f.labels);

  const std::string png = DatasetPaths::DepthPng(recording_dir, f.id);
  const std::string npy = Join(recording_dir, "Depth", f.id + "_depth.npy");
  std::error_code ec;
  if (fs::is_regular_file(png, ec)) {
    f.depth_path = png;
  } else if (fs::is_regular_file(npy, ec)) {
    f.depth_path = npy;
  } else {
    Fail(label_path, "depth: neither '" + png + "' nor '" + npy + "' exists");
  }
  const Eigen::Vector2i size = ReadDepthImageSize(f.depth_path);
  if (size.x() != f.labels.image_width || size.y() != f.labels.image_height) {
    std::ostringstream os;
    os << "depth image is " << size.x() << " x " << size.y() << " but " << label_path
       << " says imageWidth x imageHeight = " << f.labels.image_width << " x "
       << f.labels.image_height << " (depth must be registered to the color image)";
    Fail(f.depth_path, os.str());
  }
  const std::string pose = DatasetPaths::Pose(recording_dir, f.id);
  if (fs::is_regular_file(pose, ec)) {
    f.pose_path = pose;
    f.X_RE = ReadPoseFile(pose);
  }
  const std::string camera = DatasetPaths::Camera(recording_dir);
  if (fs::is_regular_file(camera, ec)) f.intrinsics = ReadCameraFile(camera);
  return f;
}

}  // namespace

std::string DatasetFrame::Name() const {
  const fs::path rec(recording_dir);
  std::string r = rec.filename().string();
  if (r == part || r.empty()) return part + "/" + id;
  return part + "/" + r + "/" + id;
}

std::string DatasetPaths::Color(const std::string& d, const std::string& id) {
  return Join(d, "Color", id + "_image.png");
}
std::string DatasetPaths::DepthPng(const std::string& d, const std::string& id) {
  return Join(d, "Depth", id + "_depth.png");
}
std::string DatasetPaths::Pose(const std::string& d, const std::string& id) {
  return Join(d, "Pose", id + "_pose.txt");
}
std::string DatasetPaths::Label(const std::string& d, const std::string& id) {
  return Join(d, "Label", id + "_image.json");
}
std::string DatasetPaths::Camera(const std::string& d) { return (fs::path(d) / "camera.json").string(); }
std::string DatasetPaths::LabelImagePath(const std::string& id) {
  return "..\\Color\\" + id + "_image.png";
}

LoadedDataset LoadDataset(const std::string& root, BadSamplePolicy policy) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) Fail(root, "dataset folder does not exist");
  LoadedDataset out;
  out.root = root;
  // Recordings: folders with a Label/ subfolder, at most two levels below root (or root itself).
  std::vector<std::pair<std::string, std::string>> recordings;  // (dir, part)
  const fs::path rootp = fs::path(root).lexically_normal();
  auto consider = [&](const fs::path& dir, const std::string& part) {
    if (fs::is_directory(dir / "Label", ec)) recordings.emplace_back(dir.string(), part);
  };
  std::string root_name = rootp.filename().string();
  if (root_name.empty()) root_name = rootp.parent_path().filename().string();
  consider(rootp, root_name);
  for (const auto& e1 : fs::directory_iterator(rootp, ec)) {
    if (!e1.is_directory() || e1.path().filename() == "Label") continue;
    const std::string part = e1.path().filename().string();
    consider(e1.path(), part);
    for (const auto& e2 : fs::directory_iterator(e1.path(), ec)) {
      if (e2.is_directory() && e2.path().filename() != "Label") consider(e2.path(), part);
    }
  }
  if (recordings.empty()) {
    Fail(root, "no recording found (a folder with a Label/ subfolder, as DIR/<part>/Label or "
               "DIR/<part>/<recording>/Label)");
  }
  std::sort(recordings.begin(), recordings.end());
  for (const auto& [dir, part] : recordings) {
    std::vector<std::string> labels;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / "Label", ec)) {
      if (e.is_regular_file() && e.path().extension() == ".json") labels.push_back(e.path().string());
    }
    std::sort(labels.begin(), labels.end());
    for (const std::string& label : labels) {
      try {
        out.frames.push_back(LoadFrame(dir, part, label));
      } catch (const std::exception& e) {
        if (policy == BadSamplePolicy::kThrow) throw;
        out.skipped.push_back({label, e.what()});
      }
    }
  }
  return out;
}

DepthImage LoadFrameDepth(const DatasetFrame& frame) { return ReadDepth(frame.depth_path); }

Eigen::Isometry3d ReadPoseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "cannot open pose file (missing or unreadable)");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    std::string line;
    do {
      if (!std::getline(in, line)) {
        Fail(path, "row " + std::to_string(r) + ": missing (need 4 rows of 4 numbers, X_RE)");
      }
    } while (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#');
    std::istringstream ls(line);
    for (int c = 0; c < 4; ++c) {
      if (!(ls >> m(r, c)) || !std::isfinite(m(r, c))) {
        Fail(path, "row " + std::to_string(r) + ": '" + line + "' needs 4 finite numbers");
      }
    }
  }
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    Fail(path, "row 3: must be 0 0 0 1 (a homogeneous transform)");
  }
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() < 0.0) {
    Fail(path, "rows 0-2: the rotation part is not a rotation (orthonormal, det +1, to 1e-6)");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = m.topRightCorner<3, 1>();
  return X;
}

void WritePoseFile(const Eigen::Isometry3d& X_RE, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) Fail(path, "cannot open pose file for writing");
  out << std::setprecision(17);
  const Eigen::Matrix4d m = X_RE.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out << (c ? " " : "") << m(r, c);
    out << "\n";
  }
  if (!out) Fail(path, "write failed");
}

CameraIntrinsics ReadCameraFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "cannot open camera file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    Fail(path, std::string("JSON: malformed: ") + e.what());
  }
  auto number = [&](const char* key) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number()) {
      Fail(path, std::string(key) + ": missing or not a number");
    }
    return j[key].get<double>();
  };
  try {
    return CameraIntrinsics(static_cast<int>(number("width")), static_cast<int>(number("height")),
                            number("fx"), number("fy"), number("cx"), number("cy"));
  } catch (const std::invalid_argument& e) {
    Fail(path, e.what());
  }
}

void WriteCameraFile(const CameraIntrinsics& k, const std::string& path) {
  nlohmann::ordered_json j;
  j["width"] = k.width();
  j["height"] = k.height();
  j["fx"] = k.fx();
  j["fy"] = k.fy();
  j["cx"] = k.cx();
  j["cy"] = k.cy();
  std::ofstream out(path, std::ios::trunc);
  if (!out) Fail(path, "cannot open camera file for writing");
  out << j.dump(2) << "\n";
}

DatasetSplit SplitDataset(const std::vector<DatasetFrame>& frames, double validation_fraction,
                          double test_fraction, std::uint64_t seed, SplitUnit unit) {
  if (!(validation_fraction >= 0.0 && test_fraction >= 0.0 &&
        validation_fraction + test_fraction <= 1.0)) {
    std::ostringstream os;
    os << "SplitDataset: validation_fraction " << validation_fraction << " and test_fraction "
       << test_fraction << " must be >= 0 and sum to <= 1";
    throw std::invalid_argument(os.str());
  }
  // Per part, the units in a fixed order: each frame alone, or each recording's frames.
  std::map<std::string, std::map<std::string, std::vector<size_t>>> by_part;
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string key = unit == SplitUnit::kRecording ? frames[i].recording_dir : std::string();
    by_part[frames[i].part][key].push_back(i);
  }
  DatasetSplit s;
  std::mt19937_64 rng(seed);
  for (auto& [part, recordings] : by_part) {
    std::vector<std::vector<size_t>> units;
    for (auto& [recording, idx] : recordings) {
      if (unit == SplitUnit::kRecording) {
        units.push_back(idx);
      } else {
        for (const size_t i : idx) units.push_back({i});
      }
    }
    // Fisher-Yates with our own draws: std::shuffle's algorithm differs between libraries.
    for (size_t i = units.size(); i > 1; --i) std::swap(units[i - 1], units[rng() % i]);
    const size_t n = units.size();
    size_t nv = static_cast<size_t>(std::lround(validation_fraction * n));
    size_t nt = std::min(n - nv, static_cast<size_t>(std::lround(test_fraction * n)));
    if (unit == SplitUnit::kRecording && n == 1) nv = nt = 0;  // one scene cannot be split
    for (size_t k = 0; k < n; ++k) {
      auto& side = k < nv ? s.validation : k < nv + nt ? s.test : s.train;
      for (const size_t i : units[k]) side.push_back(frames[i]);
    }
  }
  return s;
}

SplitUnit ParseSplitUnit(const std::string& text) {
  if (text == "frame") return SplitUnit::kFrame;
  if (text == "recording") return SplitUnit::kRecording;
  throw std::invalid_argument("unknown split unit '" + text + "' (frame or recording)");
}

std::string HashDatasetFiles(const std::vector<DatasetFrame>& frames) {
  std::uint64_t h = kFnv1aOffset;
  for (const auto& f : frames) {
    for (const std::string& file : {f.label_path, f.depth_path}) {
      std::ifstream in(file, std::ios::binary);
      if (!in) Fail(file, "cannot open for hashing");
      char buf[1 << 16];
      while (in.read(buf, sizeof buf) || in.gcount() > 0) h = Fnv1a64(buf, static_cast<size_t>(in.gcount()), h);
    }
  }
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

}  // namespace tracepick::perception
