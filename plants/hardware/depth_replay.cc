#include "tracepick/plants/hardware/depth_replay.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "tracepick/perception/image_io.h"

namespace tracepick::hardware {

DepthReplaySource::DepthReplaySource(const std::string& index_path) : index_path_(index_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(index_path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("depth replay " + index_path + ": " + e.what());
  }
  auto need = [&](const YAML::Node& n, const char* key, const std::string& where) {
    if (!n[key]) throw std::invalid_argument("depth replay " + index_path + ": " + where + " has no '" + key + "'");
    return n[key];
  };
  try {
    const YAML::Node k = need(root, "intrinsics", "the index");
    intrinsics_ = perception::CameraIntrinsics(need(k, "width", "intrinsics").as<int>(), need(k, "height", "intrinsics").as<int>(),
                                               need(k, "fx", "intrinsics").as<double>(), need(k, "fy", "intrinsics").as<double>(),
                                               need(k, "cx", "intrinsics").as<double>(), need(k, "cy", "intrinsics").as<double>());
    if (root["loop"]) loop_ = root["loop"].as<bool>();
    const YAML::Node frames = need(root, "frames", "the index");
    const std::filesystem::path dir = std::filesystem::path(index_path).parent_path();
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::string where = "frame " + std::to_string(i);
      Frame f;
      const std::filesystem::path p = need(frames[i], "depth", where).as<std::string>();
      f.depth_path = (p.is_absolute() ? p : dir / p).string();
      // No pose: a scene recorded without one, seen from wherever the camera is now (the plant
      // fills X_RC in from FK, as for a live camera): dry runs on a real arm without a camera.
      if (const YAML::Node pose = frames[i]["X_RC"]) {
        const auto x = pose.as<std::vector<double>>();
        if (x.size() != 7)
          throw std::invalid_argument("depth replay " + index_path + ": " + where + " X_RC has " + std::to_string(x.size()) +
                                      " numbers, expected 7 (x y z qw qx qy qz)");
        Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
        if (!(std::abs(q.norm() - 1.0) < 1e-3))
          throw std::invalid_argument("depth replay " + index_path + ": " + where + " X_RC quaternion has norm " +
                                      std::to_string(q.norm()) + ", expected 1");
        Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
        X_RC.linear() = q.normalized().toRotationMatrix();
        X_RC.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
        f.X_RC = X_RC;
      }
      frames_.push_back(f);
    }
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("depth replay " + index_path + ": " + e.what());
  }
  if (frames_.empty()) throw std::invalid_argument("depth replay " + index_path + ": no frames");
}

DepthCapture DepthReplaySource::Capture() {
  const Frame& f = frames_[static_cast<std::size_t>(next_)];
  DepthCapture c;
  c.depth = perception::ReadDepth(f.depth_path);
  if (c.depth.width() != intrinsics_.width() || c.depth.height() != intrinsics_.height())
    throw std::runtime_error("depth replay " + index_path_ + ": " + f.depth_path + " is " + std::to_string(c.depth.width()) +
                             "x" + std::to_string(c.depth.height()) + ", the intrinsics say " +
                             std::to_string(intrinsics_.width()) + "x" + std::to_string(intrinsics_.height()));
  c.intrinsics = intrinsics_;
  c.X_RC = f.X_RC;
  if (next_ + 1 < num_frames()) ++next_;
  else if (loop_) next_ = 0;
  return c;
}

}  // namespace tracepick::hardware
