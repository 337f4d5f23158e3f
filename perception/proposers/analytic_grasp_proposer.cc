#include "tracepick/perception/proposers/analytic_grasp_proposer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "tracepick/perception/labels/grasp_rectangle.h"
#include "tracepick/perception/proposers/proposer_inputs.h"

namespace tracepick::perception {

using systems::Context;

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void BadField(const char* field, double value, const char* requirement) {
  std::ostringstream os;
  os << "AnalyticGraspProposerConfig: " << field << " " << value << " must be " << requirement;
  throw std::invalid_argument(os.str());
}

void CheckPositive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) BadField(field, value, "positive and finite");
}

void CheckNonNegative(const char* field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) BadField(field, value, "finite and >= 0");
}

void CheckUnit(const char* field, double value, bool zero_allowed) {
  const bool ok = std::isfinite(value) && value <= 1.0 && (zero_allowed ? value >= 0.0 : value > 0.0);
  if (!ok) BadField(field, value, zero_allowed ? "in [0, 1]" : "in (0, 1]");
}

void CheckList(const char* field, const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument(std::string("AnalyticGraspProposerConfig: ") + field + " is empty");
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      std::ostringstream os;
      os << "AnalyticGraspProposerConfig: " << field << "[" << i << "] " << values[i] << " is not finite";
      throw std::invalid_argument(os.str());
    }
  }
}

double Gaussian(double x, double sigma) { return std::exp(-0.5 * (x / sigma) * (x / sigma)); }

// The median of 9 values by a branchless exchange network (19 min/max pairs; Paeth's opt_med9).
float Median9(float* p) {
  auto sort2 = [](float& a, float& b) {
    const float lo = std::min(a, b);
    b = std::max(a, b);
    a = lo;
  };
  sort2(p[1], p[2]); sort2(p[4], p[5]); sort2(p[7], p[8]);
  sort2(p[0], p[1]); sort2(p[3], p[4]); sort2(p[6], p[7]);
  sort2(p[1], p[2]); sort2(p[4], p[5]); sort2(p[7], p[8]);
  sort2(p[0], p[3]); sort2(p[5], p[8]); sort2(p[4], p[7]);
  sort2(p[3], p[6]); sort2(p[1], p[4]); sort2(p[2], p[5]);
  sort2(p[4], p[7]); sort2(p[4], p[2]); sort2(p[6], p[4]);
  sort2(p[4], p[2]);
  return p[4];
}

// Everything the two searches share about one frame. Depth is read through a 3 x 3 median of the
// valid neighbours inside a window around the ROI (raw depth outside it): single pixels carry
// the camera's noise (~0.8 mm at 0.45 m for a D435), and neighbour differences of raw pixels would
// cross a 3 mm edge threshold at a few percent of all pixels; the median keeps real steps where
// they are. Speckle holes are filled (FillHole); larger holes stay holes.
class Frame {
 public:
  Frame(const DepthImage& depth, const CameraIntrinsics& K, int u0, int v0, int u1, int v1)
      : depth(depth), K(K), f(std::sqrt(K.fx() * K.fy())), inv_fx_(1.0 / K.fx()), inv_fy_(1.0 / K.fy()) {
    u0_ = std::max(0, u0);
    v0_ = std::max(0, v0);
    const int ue = std::min(depth.width() - 1, u1);
    const int ve = std::min(depth.height() - 1, v1);
    w_ = std::max(0, ue - u0_ + 1);
    h_ = std::max(0, ve - v0_ + 1);
    filtered_.assign(static_cast<size_t>(w_) * h_, 0.0f);
    const DepthImage::Matrix& raw = depth.data();
    float values[9];
    for (int v = v0_; v <= ve; ++v) {
      for (int u = u0_; u <= ue; ++u) {
        float& out = filtered_[(v - v0_) * w_ + (u - u0_)];
        if (!depth.IsValid(u, v)) {
          out = FillHole(u, v, values);
          continue;
        }
        if (u > 0 && v > 0 && u + 1 < depth.width() && v + 1 < depth.height()) {
          bool all = true;
          for (int k = 0; k < 9; ++k) {
            values[k] = raw(v - 1 + k / 3, u - 1 + k % 3);
            all = all && values[k] > 0.0f;  // fails for 0 and NaN alike (DepthImage allows only >= 0)
          }
          if (all) {
            out = Median9(values);
            continue;
          }
        }
        int n = 0;  // at a hole or the border: the median of the valid neighbours
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            if (depth.IsValid(u + du, v + dv)) values[n++] = depth(u + du, v + dv);
          }
        }
        SortSmall(values, n);
        out = n % 2 ? values[n / 2] : 0.5f * (values[n / 2 - 1] + values[n / 2]);
      }
    }
  }

  // A hole with at least 6 valid neighbours of 8 is a speckle (dropout), not missing geometry:
  // it takes their median. Larger holes (occlusion bands at edges) stay.
  float FillHole(int u, int v, float* values) const {
    int n = 0;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        if (depth.IsValid(u + du, v + dv)) values[n++] = depth(u + du, v + dv);
      }
    }
    if (n < 6) return 0.0f;
    SortSmall(values, n);
    return n % 2 ? values[n / 2] : 0.5f * (values[n / 2 - 1] + values[n / 2]);
  }

  static void SortSmall(float* values, int n) {  // insertion sort: at most 9 values
    for (int i = 1; i < n; ++i) {
      const float x = values[i];
      int j = i;
      for (; j > 0 && values[j - 1] > x; --j) values[j] = values[j - 1];
      values[j] = x;
    }
  }

  // The (filtered) depth at a pixel of the image; 0 for a hole.
  float Z(int u, int v) const {
    if (u >= u0_ && v >= v0_ && u < u0_ + w_ && v < v0_ + h_) return filtered_[(v - v0_) * w_ + (u - u0_)];
    return depth.IsValid(u, v) ? depth(u, v) : 0.0f;
  }
  bool Valid(int u, int v) const { return depth.Contains(u, v) && Z(u, v) > 0.0f; }

  // Lateral (camera x, y) position of pixel (u, v) at z-depth z.
  Eigen::Vector2d Lateral(double u, double v, double z) const {
    return Eigen::Vector2d((u - K.cx()) / K.fx() * z, (v - K.cy()) / K.fy() * z);
  }
  Eigen::Vector3d Point(int u, int v) const {
    const double z = Z(u, v);
    return Eigen::Vector3d((u - K.cx()) * inv_fx_ * z, (v - K.cy()) * inv_fy_ * z, z);
  }
  Eigen::Vector2d Pixel(const Eigen::Vector2d& lateral, double z) const {
    return Eigen::Vector2d(K.fx() * lateral.x() / z + K.cx(), K.fy() * lateral.y() / z + K.cy());
  }

  const DepthImage& depth;
  const CameraIntrinsics& K;
  const double f;  // sqrt(fx fy): metres at depth z span m f / z pixels

 private:
  double inv_fx_;
  double inv_fy_;
  int u0_{0}, v0_{0}, w_{0}, h_{0};
  std::vector<float> filtered_;
};

// The surface connected to the ROI: region growing (4-neighbours, neighbour jumps <=
// discontinuity) from the valid pixel nearest the ROI pixel, inside a window of segment_radius.
struct Segment {
  int u0{0}, v0{0}, u1{-1}, v1{-1}, w{0};
  std::vector<std::uint8_t> mask;            // window-sized
  std::vector<std::pair<int, int>> pixels;   // seed first
  bool reaches_limit{false};                 // touches the window or image border: not one part

  bool Contains(int u, int v) const {
    return u >= u0 && u <= u1 && v >= v0 && v <= v1 && mask[(v - v0) * w + (u - u0)];
  }
};

Segment GrowSegment(const Frame& frame, int ur, int vr, const AnalyticGraspProposerConfig& config) {
  Segment seg;
  const DepthImage& depth = frame.depth;
  // Seed: the valid pixel nearest the ROI pixel (first in raster order on ties).
  int su = -1;
  int sv = -1;
  int best_r2 = std::numeric_limits<int>::max();
  const int rs = config.roi_depth_radius_px;
  for (int v = vr - rs; v <= vr + rs; ++v) {
    for (int u = ur - rs; u <= ur + rs; ++u) {
      const int r2 = (u - ur) * (u - ur) + (v - vr) * (v - vr);
      if (r2 <= rs * rs && r2 < best_r2 && frame.Valid(u, v)) {
        best_r2 = r2;
        su = u;
        sv = v;
      }
    }
  }
  if (su < 0) return seg;
  const double z_seed = frame.Z(su, sv);
  const int reach = static_cast<int>(std::ceil(config.segment_radius * frame.f / z_seed));
  seg.u0 = std::max(0, su - reach);
  seg.v0 = std::max(0, sv - reach);
  seg.u1 = std::min(depth.width() - 1, su + reach);
  seg.v1 = std::min(depth.height() - 1, sv + reach);
  seg.w = seg.u1 - seg.u0 + 1;
  seg.mask.assign(static_cast<size_t>(seg.w) * (seg.v1 - seg.v0 + 1), 0);
  seg.pixels.emplace_back(su, sv);
  seg.mask[(sv - seg.v0) * seg.w + (su - seg.u0)] = 1;
  const float jump = static_cast<float>(config.discontinuity);
  for (size_t i = 0; i < seg.pixels.size(); ++i) {
    const auto [u, v] = seg.pixels[i];
    if (u == seg.u0 || u == seg.u1 || v == seg.v0 || v == seg.v1) seg.reaches_limit = true;
    const float z = frame.Z(u, v);
    const int nu[4] = {u + 1, u - 1, u, u};
    const int nv[4] = {v, v, v + 1, v - 1};
    for (int k = 0; k < 4; ++k) {
      if (nu[k] < seg.u0 || nu[k] > seg.u1 || nv[k] < seg.v0 || nv[k] > seg.v1) continue;
      std::uint8_t& mark = seg.mask[(nv[k] - seg.v0) * seg.w + (nu[k] - seg.u0)];
      if (mark || !frame.Valid(nu[k], nv[k]) || std::abs(frame.Z(nu[k], nv[k]) - z) > jump) continue;
      mark = 1;
      seg.pixels.emplace_back(nu[k], nv[k]);
    }
  }
  return seg;
}

// ------------------------------------------------------------------------------------ suction

std::vector<SuctionCandidate> ProposeSuction(const Frame& frame, const Segment& segment, int ur, int vr,
                                             const Eigen::Vector2d& roi, double z_roi,
                                             const AnalyticGraspProposerConfig& config) {
  const DepthImage& depth = frame.depth;
  const double radius_px = config.search_radius * frame.f / z_roi;
  const int reach = static_cast<int>(std::ceil(radius_px));
  const int margin = static_cast<int>(std::ceil(config.edge_margin * frame.f / z_roi));
  const float jump = static_cast<float>(config.discontinuity);

  // Edge pixels in the window the margin test reads (both pixels of a jump are marked).
  const int u0 = std::max(0, ur - reach - margin - 1);
  const int v0 = std::max(0, vr - reach - margin - 1);
  const int u1 = std::min(depth.width() - 1, ur + reach + margin + 1);
  const int v1 = std::min(depth.height() - 1, vr + reach + margin + 1);
  const int w = u1 - u0 + 1;
  const int h = v1 - v0 + 1;
  std::vector<std::uint8_t> edge(static_cast<size_t>(w) * h, 0);
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      if (!frame.Valid(u, v)) continue;
      // Next to a hole (what the camera missed, e.g. the occlusion band at a part's edge, or the
      // image border): the pad must stay off unknown ground as off a step.
      if (!frame.Valid(u - 1, v) || !frame.Valid(u + 1, v) || !frame.Valid(u, v - 1) || !frame.Valid(u, v + 1)) {
        edge[(v - v0) * w + (u - u0)] = 1;
      }
      const float z = frame.Z(u, v);
      if (u < u1 && frame.Valid(u + 1, v) && std::abs(frame.Z(u + 1, v) - z) > jump) {
        edge[(v - v0) * w + (u - u0)] = edge[(v - v0) * w + (u + 1 - u0)] = 1;
      }
      if (v < v1 && frame.Valid(u, v + 1) && std::abs(frame.Z(u, v + 1) - z) > jump) {
        edge[(v - v0) * w + (u - u0)] = edge[(v + 1 - v0) * w + (u - u0)] = 1;
      }
    }
  }
  auto near_edge = [&](int uc, int vc, int margin) {
    for (int v = std::max(v0, vc - margin); v <= std::min(v1, vc + margin); ++v) {
      for (int u = std::max(u0, uc - margin); u <= std::min(u1, uc + margin); ++u) {
        if ((u - uc) * (u - uc) + (v - vc) * (v - vc) <= margin * margin && edge[(v - v0) * w + (u - u0)]) return true;
      }
    }
    return false;
  };

  std::vector<SuctionCandidate> scored;
  const Eigen::Vector2d roi_lateral = frame.Lateral(roi.x(), roi.y(), z_roi);
  const int stride = config.suction_stride_px;
  // The pad's disc at grid pixels of the search disc, at least edge_margin (m) from any edge.
  const auto score = [&](double pad_radius, double edge_margin) {
    const int pad_margin = static_cast<int>(std::ceil(edge_margin * frame.f / z_roi));
    for (int dv = -(reach / stride) * stride; dv <= reach; dv += stride) {
      for (int du = -(reach / stride) * stride; du <= reach; du += stride) {
        if (du * du + dv * dv > radius_px * radius_px) continue;
        const int uc = ur + du;
        const int vc = vr + dv;
        // Only the surface the pen touched: not the floor or a neighbour next to the part.
        if (!segment.Contains(uc, vc) || near_edge(uc, vc, pad_margin)) continue;
        // Plane fit (PCA) of the pad disc's points, relative to the centre point for precision.
        const Eigen::Vector3d pc = frame.Point(uc, vc);
        const double pad_px = pad_radius * frame.f / pc.z();
        const int pad_reach = static_cast<int>(std::floor(pad_px));
        int total = 0;
        int valid = 0;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Matrix3d sum2 = Eigen::Matrix3d::Zero();
        // A plane needs no every pixel: sample the disc on a grid of ~12 per diameter (>= 100 points).
        const int step = std::max(1, pad_reach / 6);
        const int start = (pad_reach / step) * step;
        for (int v = vc - start; v <= vc + pad_reach; v += step) {
          for (int u = uc - start; u <= uc + pad_reach; u += step) {
            if ((u - uc) * (u - uc) + (v - vc) * (v - vc) > pad_px * pad_px) continue;
            ++total;  // off-image pixels count as holes: the pad may hang over what the camera missed
            if (!frame.Valid(u, v)) continue;
            ++valid;
            const Eigen::Vector3d p = frame.Point(u, v) - pc;
            sum += p;
            sum2.noalias() += p * p.transpose();
          }
        }
        if (valid < 3 || valid < config.min_pad_coverage * total) continue;
        const Eigen::Vector3d mean = sum / valid;
        const Eigen::Matrix3d cov = sum2 / valid - mean * mean.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        const double rms = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
        const Eigen::Vector3d normal = eig.eigenvectors().col(0);
        const double cos_tilt = std::min(1.0, std::abs(normal.dot(pc.normalized())));
        const double tilt = std::acos(cos_tilt);
        if (tilt > config.max_tilt) continue;
        const double d = (frame.Lateral(uc, vc, pc.z()) - roi_lateral).norm();
        const double quality = Gaussian(rms, config.flatness_sigma) * Gaussian(tilt, config.tilt_sigma) *
                               Gaussian(d, config.roi_sigma);
        scored.push_back(SuctionCandidate{true, static_cast<double>(uc), static_cast<double>(vc), quality});
      }
    }
  };
  score(config.pad_radius, config.edge_margin);
  // A face too narrow for the 30 mm pad (a housing's 40 mm top seen with its edges' noise): the
  // 10 mm pad, as far from the edges as its own radius.
  if (scored.empty() && config.small_pad_radius > 0.0) score(config.small_pad_radius, config.small_pad_radius);

  // Best first (ties keep raster order: deterministic), then non-maximum suppression.
  std::stable_sort(scored.begin(), scored.end(),
                   [](const SuctionCandidate& a, const SuctionCandidate& b) { return a.quality > b.quality; });
  std::vector<SuctionCandidate> kept;
  const double min_d2 = static_cast<double>(config.nms_min_distance_px) * config.nms_min_distance_px;
  for (const SuctionCandidate& c : scored) {
    if (static_cast<int>(kept.size()) >= config.top_k) break;
    if (!kept.empty() && c.quality < config.min_quality) break;
    bool suppressed = false;
    for (const SuctionCandidate& k : kept) {
      if ((c.u - k.u) * (c.u - k.u) + (c.v - k.v) * (c.v - k.v) < min_d2) {
        suppressed = true;
        break;
      }
    }
    if (!suppressed) kept.push_back(c);
  }
  return kept;
}

// ---------------------------------------------------------------------------------------- jaw

std::vector<GraspCandidate> ProposeJaw(const Frame& frame, const Segment& seg,
                                       const AnalyticGraspProposerConfig& config) {
  const DepthImage& depth = frame.depth;
  const std::vector<std::pair<int, int>>& segment = seg.pixels;
  const bool reaches_limit = seg.reaches_limit;
  // 2-D PCA of the lateral points (kept as float arrays: the band loop below runs over all of them
  // for every closing line tried, and vectorizes).
  const size_t n_points = segment.size();
  std::vector<float> xs(n_points), ys(n_points), zs(n_points);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < n_points; ++i) {
    const Eigen::Vector3d p = frame.Point(segment[i].first, segment[i].second);
    xs[i] = static_cast<float>(p.x());
    ys[i] = static_cast<float>(p.y());
    zs[i] = static_cast<float>(p.z());
    centroid += p.head<2>();
  }
  centroid /= static_cast<double>(n_points);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (size_t i = 0; i < n_points; ++i) {
    const Eigen::Vector2d d(xs[i] - centroid.x(), ys[i] - centroid.y());
    cov.noalias() += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov / static_cast<double>(n_points));
  const Eigen::Vector2d minor = eig.eigenvectors().col(0);
  const Eigen::Vector2d major(-minor.y(), minor.x());

  // Where the closing line goes through, and what the jaw centre should stay close to.
  Eigen::Vector2d anchor(xs[0], ys[0]);  // the seed
  Eigen::Vector2d reference = anchor;
  if (!reaches_limit) {
    reference = centroid;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < n_points; ++i) {
      const double d2 = (Eigen::Vector2d(xs[i], ys[i]) - centroid).squaredNorm();
      if (d2 < best) {
        best = d2;
        anchor = Eigen::Vector2d(xs[i], ys[i]);
      }
    }
  }

  std::vector<GraspCandidate> scored;
  const float half_finger = static_cast<float>(0.5 * config.finger_width);
  for (const double offset : config.jaw_line_offsets) {
    for (const double angle : config.jaw_angle_offsets) {
      const double c = std::cos(angle);
      const double s = std::sin(angle);
      const Eigen::Vector2d close = c * minor + s * major;  // closing direction
      const Eigen::Vector2d across(-close.y(), close.x());
      const Eigen::Vector2d p0 = anchor + offset * major;
      // The segment under the fingers: points within half a finger width of the closing line.
      const float px0 = static_cast<float>(p0.x()), py0 = static_cast<float>(p0.y());
      const float cx = static_cast<float>(close.x()), cy = static_cast<float>(close.y());
      const float ax = static_cast<float>(across.x()), ay = static_cast<float>(across.y());
      float t_min = std::numeric_limits<float>::infinity();
      float t_max = -t_min;
      float z_sum = 0.0f;
      int count = 0;
      for (size_t i = 0; i < n_points; ++i) {
        const float dx = xs[i] - px0;
        const float dy = ys[i] - py0;
        const bool in_band = std::abs(dx * ax + dy * ay) <= half_finger;
        const float t = dx * cx + dy * cy;
        t_min = in_band ? std::min(t_min, t) : t_min;
        t_max = in_band ? std::max(t_max, t) : t_max;
        z_sum += in_band ? zs[i] : 0.0f;
        count += in_band;
      }
      if (count == 0) continue;
      const double z_face = z_sum / count;  // the face is continuous: its mean depth is robust
      const double pitch = z_face / frame.f;  // one pixel, in metres, at the face
      // Stereo loses a band on both sides of a depth jump (plants/rendering/depth_noise.h): where
      // the face ends in a hole, its edge lies in the middle of the hole run along the line.
      double t_lo = t_min;
      double t_hi = t_max;
      const int max_walk = static_cast<int>(std::ceil(config.finger_thickness / pitch));
      for (const double side : {-1.0, 1.0}) {
        const double t_end = side > 0 ? t_max : t_min;
        int holes = 0;
        for (int k = 1; k <= max_walk; ++k) {
          const Eigen::Vector2d uv = frame.Pixel(p0 + (t_end + side * k * pitch) * close, z_face);
          const int u = static_cast<int>(std::floor(uv.x() + 0.5));
          const int v = static_cast<int>(std::floor(uv.y() + 0.5));
          if (!depth.Contains(u, v) || frame.Valid(u, v)) break;
          ++holes;
        }
        (side > 0 ? t_hi : t_lo) += side * 0.5 * holes * pitch;
      }
      const double extent = t_hi - t_lo + pitch;  // pixel centres span one pixel less than the part
      const double opening = extent + config.jaw_clearance;
      const Eigen::Vector2d centre = p0 + 0.5 * (t_lo + t_hi) * close;

      double fit = 1.0;
      if (opening > config.jaw_max_opening) {
        fit = config.jaw_clearance > 0.0
                  ? std::clamp((config.jaw_max_opening - extent) / config.jaw_clearance, 0.0, 1.0)
                  : 0.0;
      }
      // Finger footprints just outside the opening, sampled at one pixel.
      double free_quality = 1.0;
      const int n_along = std::max(1, static_cast<int>(std::round(config.finger_thickness / pitch)));
      const int n_across = std::max(1, static_cast<int>(std::round(config.finger_width / pitch)));
      for (const double side : {-1.0, 1.0}) {
        const Eigen::Vector2d foot = centre + side * (0.5 * opening + 0.5 * config.finger_thickness) * close;
        int free = 0;
        for (int i = 0; i < n_along; ++i) {
          for (int j = 0; j < n_across; ++j) {
            const double a = ((i + 0.5) / n_along - 0.5) * config.finger_thickness;
            const double b = ((j + 0.5) / n_across - 0.5) * config.finger_width;
            const Eigen::Vector2d uv = frame.Pixel(foot + a * close + b * across, z_face);
            const int u = static_cast<int>(std::floor(uv.x() + 0.5));
            const int v = static_cast<int>(std::floor(uv.y() + 0.5));
            if (!depth.Contains(u, v)) continue;  // unseen: not known to be free
            if (!frame.Valid(u, v) || frame.Z(u, v) >= z_face + config.finger_depth) ++free;
          }
        }
        const double fraction = static_cast<double>(free) / (n_along * n_across);
        free_quality *= fraction * fraction;
      }
      const double prior = 1.0 - config.angle_prior_weight * s * s;
      const double quality =
          fit * free_quality * prior * Gaussian((centre - reference).norm(), config.centre_sigma);
      const Eigen::Vector2d uv = frame.Pixel(centre, z_face);
      const double theta = WrapGraspAngle(std::atan2(frame.K.fy() * close.y(), frame.K.fx() * close.x()));
      scored.push_back(GraspCandidate{true, uv.x(), uv.y(), theta, opening * frame.f / z_face, quality});
    }
  }

  std::stable_sort(scored.begin(), scored.end(),
                   [](const GraspCandidate& a, const GraspCandidate& b) { return a.quality > b.quality; });
  std::vector<GraspCandidate> kept;
  const double min_d2 = static_cast<double>(config.nms_min_distance_px) * config.nms_min_distance_px;
  for (const GraspCandidate& g : scored) {
    if (static_cast<int>(kept.size()) >= config.top_k) break;
    if (!kept.empty() && g.quality < config.min_quality) break;
    bool suppressed = false;
    for (const GraspCandidate& k : kept) {
      double dtheta = std::abs(g.theta - k.theta);
      dtheta = std::min(dtheta, kPi - dtheta);
      if ((g.u - k.u) * (g.u - k.u) + (g.v - k.v) * (g.v - k.v) < min_d2 && dtheta < config.nms_angle) {
        suppressed = true;
        break;
      }
    }
    if (!suppressed) kept.push_back(g);
  }
  return kept;
}

}  // namespace

void AnalyticGraspProposerConfig::Validate() const {
  CheckPositive("search_radius", search_radius);
  CheckPositive("discontinuity", discontinuity);
  if (roi_depth_radius_px < 0) BadField("roi_depth_radius_px", roi_depth_radius_px, ">= 0");
  if (top_k < 1) BadField("top_k", top_k, ">= 1");
  CheckUnit("min_quality", min_quality, true);
  if (nms_min_distance_px < 0) BadField("nms_min_distance_px", nms_min_distance_px, ">= 0");
  if (suction_stride_px < 1) BadField("suction_stride_px", suction_stride_px, ">= 1");
  CheckPositive("pad_radius", pad_radius);
  CheckNonNegative("edge_margin", edge_margin);
  CheckNonNegative("small_pad_radius", small_pad_radius);
  CheckUnit("min_pad_coverage", min_pad_coverage, false);
  CheckPositive("flatness_sigma", flatness_sigma);
  CheckPositive("tilt_sigma", tilt_sigma);
  if (!(std::isfinite(max_tilt) && max_tilt > 0.0 && max_tilt <= kPi / 2)) {
    BadField("max_tilt", max_tilt, "in (0, pi/2] rad");
  }
  CheckPositive("roi_sigma", roi_sigma);
  CheckPositive("jaw_max_opening", jaw_max_opening);
  CheckNonNegative("jaw_clearance", jaw_clearance);
  CheckPositive("finger_width", finger_width);
  CheckPositive("finger_thickness", finger_thickness);
  CheckPositive("finger_depth", finger_depth);
  CheckPositive("segment_radius", segment_radius);
  CheckList("jaw_angle_offsets", jaw_angle_offsets);
  CheckList("jaw_line_offsets", jaw_line_offsets);
  CheckUnit("angle_prior_weight", angle_prior_weight, true);
  CheckPositive("centre_sigma", centre_sigma);
  CheckNonNegative("nms_angle", nms_angle);
}

GraspCandidates ProposeAnalyticGrasps(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                                      const Eigen::Vector2d& roi_center, const AnalyticGraspProposerConfig& config) {
  config.Validate();
  CheckProposerInputs(depth, intrinsics, roi_center);
  if (intrinsics.has_distortion()) {
    throw std::invalid_argument("the intrinsics have lens distortion, which the analytic proposer does not model");
  }
  GraspCandidates result;
  int ur = 0;
  int vr = 0;
  if (!RoiPixel(intrinsics, roi_center, &ur, &vr)) return result;
  const double z_roi = depth.MedianDepth(ur, vr, config.roi_depth_radius_px);
  if (!(z_roi > 0.0)) return result;
  // The filtered window covers the segment's growth window (the seed is within roi_depth_radius_px).
  const double f = std::sqrt(intrinsics.fx() * intrinsics.fy());
  const double window = std::max(config.segment_radius, config.search_radius + config.edge_margin);
  const int reach = static_cast<int>(std::ceil(window * f / z_roi)) + config.roi_depth_radius_px + 2;
  const Frame frame(depth, intrinsics, ur - reach, vr - reach, ur + reach, vr + reach);
  const Segment segment = GrowSegment(frame, ur, vr, config);
  if (segment.pixels.size() < 3) return result;
  result.suction = ProposeSuction(frame, segment, ur, vr, roi_center, z_roi, config);
  result.grasp = ProposeJaw(frame, segment, config);
  return result;
}

AnalyticGraspProposer::AnalyticGraspProposer(const AnalyticGraspProposerConfig& config) : config_(config) {
  config_.Validate();
  const CameraIntrinsics model = CameraIntrinsics::RealSenseD435iDepth640x480();
  DeclareAbstractInputPort(kProposerDepthPort, DepthImage(model.width(), model.height()));
  DeclareAbstractInputPort(kProposerIntrinsicsPort, model);
  DeclareVectorInputPort(kProposerRoiCenterPort, 2);
  DeclareAbstractOutputPort(kProposerTopKPort, &AnalyticGraspProposer::CalcTopK, {all_input_ports_ticket()});
}

void AnalyticGraspProposer::CalcTopK(const Context& context, GraspCandidates* top_k) const {
  const auto& depth = get_input_port(0).Eval<DepthImage>(context);
  const auto& intrinsics = get_input_port(1).Eval<CameraIntrinsics>(context);
  const Eigen::VectorXd& roi = get_input_port(2).Eval(context);
  try {
    *top_k = ProposeAnalyticGrasps(depth, intrinsics, Eigen::Vector2d(roi(0), roi(1)), config_);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("AnalyticGraspProposer '" + GetPathName() + "': " + e.what());
  }
}

}  // namespace tracepick::perception
