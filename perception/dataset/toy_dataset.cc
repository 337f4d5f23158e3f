#include "tracepick/perception/dataset/toy_dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/color_image.h"
#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/perception/dataset/labelme.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/image_io.h"

namespace tracepick::perception {
namespace fs = std::filesystem;
namespace {

constexpr double kPi = 3.14159265358979323846;

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

double Normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - Uniform(rng, 0.0, 1.0), u2 = Uniform(rng, 0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

// An object standing on the table, in camera coordinates (x right, y down, z along the optical
// axis; the table is the plane z = H).
struct ToyObject {
  bool box{true};
  Eigen::Vector2d p{Eigen::Vector2d::Zero()};  // footprint centre (x, y), m
  double yaw{0.0};                              // box: local x axis angle in the x-y plane
  double a{0.0}, b{0.0};                        // box half sizes along local x, y (a >= b)
  double r{0.0};                                // cylinder radius
  double h{0.0};                                // height
  double BoundingRadius() const { return box ? std::hypot(a, b) : r; }
};

// The z at which the ray z * (rx, ry, 1) first enters the object's vertical prism within
// [H - h, H], or +inf if it misses.
double Hit(const ToyObject& o, const Eigen::Vector2d& ray, double H) {
  const double z_top = H - o.h;
  double lo = z_top, hi = H;
  if (o.box) {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    // Local coordinates of z * ray - p: z * q - p'.
    const Eigen::Vector2d q(c * ray.x() + s * ray.y(), -s * ray.x() + c * ray.y());
    const Eigen::Vector2d pp(c * o.p.x() + s * o.p.y(), -s * o.p.x() + c * o.p.y());
    const double half[2] = {o.a, o.b};
    for (int i = 0; i < 2; ++i) {
      if (std::abs(q(i)) < 1e-15) {
        if (std::abs(pp(i)) > half[i]) return std::numeric_limits<double>::infinity();
        continue;
      }
      double z1 = (pp(i) - half[i]) / q(i), z2 = (pp(i) + half[i]) / q(i);
      if (z1 > z2) std::swap(z1, z2);
      lo = std::max(lo, z1);
      hi = std::min(hi, z2);
    }
  } else {
    // |z ray - p|^2 <= r^2.
    const double A = ray.squaredNorm(), B = -2.0 * ray.dot(o.p), C = o.p.squaredNorm() - o.r * o.r;
    const double disc = B * B - 4.0 * A * C;
    if (disc < 0.0) return std::numeric_limits<double>::infinity();
    const double sq = std::sqrt(disc);
    lo = std::max(lo, (-B - sq) / (2.0 * A));
    hi = std::min(hi, (-B + sq) / (2.0 * A));
  }
  return lo <= hi ? lo : std::numeric_limits<double>::infinity();
}

Eigen::Vector2d Project(const CameraIntrinsics& K, const Eigen::Vector2d& xy, double z) {
  return {K.fx() * xy.x() / z + K.cx(), K.fy() * xy.y() / z + K.cy()};
}

}  // namespace

void ToyDatasetConfig::Validate() const {
  std::ostringstream os;
  if (frames_per_part < 1) os << "frames_per_part = " << frames_per_part << " must be >= 1";
  else if (width < 32 || height < 32) os << "size " << width << " x " << height << " must be >= 32 x 32";
  else if (!(std::isfinite(fx_px) && fx_px > 0.0)) os << "fx_px = " << fx_px << " must be positive";
  else if (!(std::isfinite(camera_height_m) && camera_height_m >= 0.2 && camera_height_m <= 5.0))
    os << "camera_height_m = " << camera_height_m << " must be in [0.2, 5] m";
  else if (objects_per_frame < 1 || objects_per_frame > 8)
    os << "objects_per_frame = " << objects_per_frame << " must be in [1, 8]";
  else if (!(std::isfinite(depth_noise_sigma_m) && depth_noise_sigma_m >= 0.0))
    os << "depth_noise_sigma_m = " << depth_noise_sigma_m << " must be >= 0";
  else if (!(hole_fraction >= 0.0 && hole_fraction <= 0.5))
    os << "hole_fraction = " << hole_fraction << " must be in [0, 0.5]";
  else if (parts.empty()) os << "parts is empty (use \"box\" and/or \"cylinder\")";
  else {
    for (const auto& p : parts) {
      if (p != "box" && p != "cylinder") {
        os << "parts: unknown part '" << p << "' (known: box, cylinder)";
        break;
      }
    }
  }
  if (!os.str().empty()) throw std::invalid_argument("ToyDatasetConfig: " + os.str());
}

ToyDatasetSummary WriteToyDataset(const std::string& dir, const ToyDatasetConfig& config) {
  config.Validate();
  const double H = config.camera_height_m;
  const CameraIntrinsics K(config.width, config.height, config.fx_px, config.fx_px,
                           0.5 * (config.width - 1), 0.5 * (config.height - 1));
  std::mt19937_64 rng(config.seed);
  ToyDatasetSummary summary;
  for (const std::string& part : config.parts) {
    const bool box = part == "box";
    const std::string rec = (fs::path(dir) / part / "rec_00").string();
    for (const char* sub : {"Color", "Depth", "Pose", "Label"}) {
      std::error_code ec;
      fs::create_directories(fs::path(rec) / sub, ec);
      if (ec) throw std::runtime_error(rec + "/" + sub + ": cannot create folder: " + ec.message());
    }
    WriteCameraFile(K, DatasetPaths::Camera(rec));
    for (int f = 0; f < config.frames_per_part; ++f) {
      // Objects: sized so their tops are tens of pixels wide at 0.5 m / 300 px, placed without
      // overlap, fully inside the image.
      std::vector<ToyObject> objects;
      // At the nearest top (6 cm high), so labels on the tops stay inside the image.
      const double half_w = (0.5 * config.width - 8.0) * (H - 0.06) / config.fx_px;
      const double half_h = (0.5 * config.height - 8.0) * (H - 0.06) / config.fx_px;
      for (int tries = 0; tries < 200 && static_cast<int>(objects.size()) < config.objects_per_frame;
           ++tries) {
        ToyObject o;
        o.box = box;
        o.h = Uniform(rng, 0.02, 0.06);
        if (box) {
          o.a = 0.5 * Uniform(rng, 0.06, 0.12);
          o.b = 0.5 * Uniform(rng, 0.04, 2.0 * o.a);
          o.yaw = Uniform(rng, -kPi / 2, kPi / 2);
        } else {
          o.r = Uniform(rng, 0.02, 0.04);
        }
        const double br = o.BoundingRadius();
        if (br > half_w || br > half_h) continue;
        o.p = Eigen::Vector2d(Uniform(rng, -half_w + br, half_w - br),
                              Uniform(rng, -half_h + br, half_h - br));
        bool ok = true;
        for (const auto& other : objects) {
          if ((o.p - other.p).norm() < br + other.BoundingRadius() + 0.01) ok = false;
        }
        if (ok) objects.push_back(o);
      }
      if (objects.empty()) {
        throw std::runtime_error("WriteToyDataset: no object fits the " +
                                 std::to_string(config.width) + " x " +
                                 std::to_string(config.height) + " image");
      }
      // Render depth and a shaded color image.
      DepthImage depth(config.width, config.height);
      ColorImage color(config.width, config.height);
      for (int v = 0; v < config.height; ++v) {
        for (int u = 0; u < config.width; ++u) {
          const Eigen::Vector3d ray3 = K.RayAtUnitDepth(u, v);
          const Eigen::Vector2d ray(ray3.x(), ray3.y());
          double z = H;
          bool on_object = false;
          for (const auto& o : objects) {
            const double zh = Hit(o, ray, H);
            if (zh < z) {
              z = zh;
              on_object = true;
            }
          }
          const double shade = std::clamp(1.0 - (H - z) / 0.1, 0.3, 1.0);
          const Rgb base = !on_object ? Rgb{200, 200, 200} : box ? Rgb{220, 90, 60} : Rgb{60, 110, 220};
          color.set(u, v, {static_cast<std::uint8_t>(base.r * shade),
                           static_cast<std::uint8_t>(base.g * shade),
                           static_cast<std::uint8_t>(base.b * shade)});
          if (config.depth_noise_sigma_m > 0.0) z += config.depth_noise_sigma_m * Normal(rng);
          if (config.hole_fraction > 0.0 && Uniform(rng, 0.0, 1.0) < config.hole_fraction) z = 0.0;
          depth.set(u, v, static_cast<float>(std::max(0.0, z)));
        }
      }
      // Labels at the tops.
      LabelMeFile labels;
      char id_buf[16];
      std::snprintf(id_buf, sizeof id_buf, "%04d", f);
      const std::string id = id_buf;
      labels.image_path = DatasetPaths::LabelImagePath(id);
      labels.image_width = config.width;
      labels.image_height = config.height;
      for (const auto& o : objects) {
        const double z_top = H - o.h;
        const double inscribed_px = (o.box ? o.b : o.r) * config.fx_px / z_top;
        LabelMeShape s;
        s.label = inscribed_px >= 20.0   ? LabelKind::kSuctionL
                  : inscribed_px >= 12.0 ? LabelKind::kSuctionM
                                         : LabelKind::kSuctionS;
        s.points = {Project(K, o.p, z_top)};
        labels.shapes.push_back(s);
        ++summary.suction_labels;
        // Contact points across the object at its top edge: boxes across the short side.
        const double phi = o.box ? o.yaw + kPi / 2 : Uniform(rng, -kPi / 2, kPi / 2);
        const double half = o.box ? o.b : o.r;
        const Eigen::Vector2d d(std::cos(phi), std::sin(phi));
        LabelMeShape g;
        g.label = LabelKind::kGraspO;
        g.points = {Project(K, o.p - half * d, z_top), Project(K, o.p + half * d, z_top)};
        labels.shapes.push_back(g);
        ++summary.grasp_labels;
      }
      // A camera looking straight down from H above a table at z = 0 of R (toy: X_EC = I).
      Eigen::Isometry3d X_RE = Eigen::Isometry3d::Identity();
      X_RE.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
      X_RE.translation() = Eigen::Vector3d(0.6, 0.0, H);
      WriteColorImage(color, DatasetPaths::Color(rec, id));
      WriteDepthPng(depth, DatasetPaths::DepthPng(rec, id));
      WritePoseFile(X_RE, DatasetPaths::Pose(rec, id));
      WriteLabelMe(labels, DatasetPaths::Label(rec, id));
      ++summary.frames;
    }
  }
  return summary;
}

}  // namespace tracepick::perception
