#include "tracepick/perception/labels/augmentation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace tracepick::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Our own uniform / normal draws: std:: distributions differ between standard libraries, and a
// seed should give the same augmentation everywhere.
double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double Uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); }
double StandardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - Uniform01(rng);  // (0, 1]
  const double u2 = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

int CheckSample(const FcnSample& s, const char* where) {
  const Eigen::Index S = s.input.rows();
  if (S < 1 || s.input.cols() != S) {
    std::ostringstream os;
    os << where << ": sample '" << s.name << "': input is " << s.input.cols() << " x "
       << s.input.rows() << ", expected a square crop";
    throw std::invalid_argument(os.str());
  }
  const size_t n = s.targets.size();
  if (n != 0 && n != 1 && n != 3 && n != 4) {
    std::ostringstream os;
    os << where << ": sample '" << s.name << "' has " << n
       << " targets; expected 1 (suction) or 3/4 (grasp: quality, sin, cos[, width])";
    throw std::invalid_argument(os.str());
  }
  for (size_t i = 0; i < n; ++i) {
    if (s.targets[i].rows() != S || s.targets[i].cols() != S) {
      std::ostringstream os;
      os << where << ": sample '" << s.name << "': target " << i << " is "
         << s.targets[i].cols() << " x " << s.targets[i].rows() << ", input is " << S << " x "
         << S;
      throw std::invalid_argument(os.str());
    }
  }
  return static_cast<int>(S);
}

// The similarity p' = scale R(alpha) F p + t with F = diag(1, -1) when `reflect`.
struct Similarity {
  double scale{1.0};
  double alpha{0.0};
  bool reflect{false};
  Eigen::Vector2d t{Eigen::Vector2d::Zero()};

  Eigen::Matrix2d M() const {
    Eigen::Matrix2d R;
    R << std::cos(alpha), -std::sin(alpha), std::sin(alpha), std::cos(alpha);
    Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
    if (reflect) F(1, 1) = -1.0;
    return scale * R * F;
  }
  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const { return M() * p + t; }
  double Angle(double theta) const { return WrapGraspAngle(alpha + (reflect ? -theta : theta)); }
};

// Similarity about the crop centre c: p' = c + A (p - c).
Similarity AboutCenter(int S, double scale, double alpha, bool reflect) {
  Similarity s{scale, alpha, reflect, Eigen::Vector2d::Zero()};
  const Eigen::Vector2d c = Eigen::Vector2d::Constant(0.5 * (S - 1));
  s.t = c - s.M() * c;
  return s;
}

// Snap entries that are integers up to rounding (cos(pi/2) = 6e-17) so 90 deg turns stay exact.
Eigen::Matrix2d Snapped(const Eigen::Matrix2d& m) {
  Eigen::Matrix2d r = m;
  for (int i = 0; i < 4; ++i) {
    const double k = std::round(r.data()[i]);
    if (std::abs(r.data()[i] - k) < 1e-12) r.data()[i] = k;
  }
  return r;
}

FloatImage Warp(const FloatImage& src, const Similarity& T, bool nearest, bool replicate) {
  const int S = static_cast<int>(src.rows());
  const Eigen::Matrix2d M = Snapped(T.M());
  Eigen::Vector2d t = T.t;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(t(i) - std::round(t(i))) < 1e-9) t(i) = std::round(t(i));
  }
  const bool exact = (M.array() == M.array().round()).all() &&
                     (t.array() == t.array().round()).all() && std::abs(M.determinant()) == 1.0;
  FloatImage out(S, S);
  if (exact) {
    // A pixel permutation (flips, multiples of 90 deg): copy, no interpolation.
    // Integer inverse map: source = Minv (p' - t), all entries integers here.
    const Eigen::Matrix2d Minv = M.inverse();
    const Eigen::Vector2d o = -(Minv * t);
    const int a = static_cast<int>(std::lround(Minv(0, 0))), b = static_cast<int>(std::lround(Minv(0, 1)));
    const int c = static_cast<int>(std::lround(Minv(1, 0))), d = static_cast<int>(std::lround(Minv(1, 1)));
    const int ou = static_cast<int>(std::lround(o.x())), ov = static_cast<int>(std::lround(o.y()));
    for (int v = 0; v < S; ++v) {
      for (int u = 0; u < S; ++u) out(v, u) = src(c * u + d * v + ov, a * u + b * v + ou);
    }
    return out;
  }
  cv::Mat s(S, S, CV_32FC1, const_cast<float*>(src.data()));
  cv::Mat d(S, S, CV_32FC1, out.data());
  const cv::Matx23d A(M(0, 0), M(0, 1), t(0), M(1, 0), M(1, 1), t(1));
  cv::warpAffine(s, d, A, cv::Size(S, S), nearest ? cv::INTER_NEAREST : cv::INTER_LINEAR,
                 replicate ? cv::BORDER_REPLICATE : cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

FcnSample Transform(const FcnSample& in, const Similarity& T) {
  FcnSample out;
  out.name = in.name;
  out.part = in.part;
  out.input = Warp(in.input, T, /*nearest=*/false, /*replicate=*/true);
  for (const FloatImage& t : in.targets) out.targets.push_back(Warp(t, T, true, false));
  if (out.targets.size() >= 3) {
    // Re-encode the angle: 2 theta' = 2 alpha +- 2 theta.
    // Snapped like the matrix, so flips and quarter turns re-encode exactly.
    auto snap = [](double x) { return std::abs(x - std::round(x)) < 1e-12 ? std::round(x) : x; };
    const double c2a = snap(std::cos(2.0 * T.alpha)), s2a = snap(std::sin(2.0 * T.alpha));
    FloatImage& sin2 = out.targets[1];
    FloatImage& cos2 = out.targets[2];
    for (Eigen::Index i = 0; i < sin2.size(); ++i) {
      const double s = T.reflect ? -sin2.data()[i] : sin2.data()[i];
      const double c = cos2.data()[i];
      sin2.data()[i] = static_cast<float>(s * c2a + c * s2a);
      cos2.data()[i] = static_cast<float>(c * c2a - s * s2a);
    }
    if (out.targets.size() == 4 && T.scale != 1.0) {
      out.targets[3] = (out.targets[3] * static_cast<float>(T.scale)).cwiseMin(1.0f);
    }
  }
  for (const Eigen::Vector3d& d : in.suction_discs) {
    const Eigen::Vector2d c = T.Apply(d.head<2>());
    out.suction_discs.emplace_back(c.x(), c.y(), d.z() * T.scale);
  }
  for (const GraspRectangle& g : in.grasps) {
    GraspRectangle r = g;
    r.center = T.Apply(g.center);
    r.theta = T.Angle(g.theta);
    r.width = g.width * T.scale;
    r.height = g.height * T.scale;
    out.grasps.push_back(r);
  }
  return out;
}

}  // namespace

FcnSample FlipVertical(const FcnSample& sample) {
  const int S = CheckSample(sample, "FlipVertical");
  return Transform(sample, AboutCenter(S, 1.0, 0.0, true));
}

FcnSample FlipHorizontal(const FcnSample& sample) {
  const int S = CheckSample(sample, "FlipHorizontal");
  // u -> -u is a reflection about v followed by a half turn: R(pi) diag(1, -1) = diag(-1, 1).
  return Transform(sample, AboutCenter(S, 1.0, kPi, true));
}

FcnSample Rotate(const FcnSample& sample, double angle) {
  const int S = CheckSample(sample, "Rotate");
  if (!std::isfinite(angle)) {
    std::ostringstream os;
    os << "Rotate: angle " << angle << " is not finite";
    throw std::invalid_argument(os.str());
  }
  return Transform(sample, AboutCenter(S, 1.0, angle, false));
}

FcnSample Zoom(const FcnSample& sample, double factor) {
  const int S = CheckSample(sample, "Zoom");
  if (!(std::isfinite(factor) && factor > 0.0)) {
    std::ostringstream os;
    os << "Zoom: factor " << factor << " must be positive and finite";
    throw std::invalid_argument(os.str());
  }
  return Transform(sample, AboutCenter(S, factor, 0.0, false));
}

FcnSample AddDepthNoise(const FcnSample& sample, double sigma, std::mt19937_64& rng) {
  CheckSample(sample, "AddDepthNoise");
  if (!(std::isfinite(sigma) && sigma >= 0.0)) {
    std::ostringstream os;
    os << "AddDepthNoise: sigma " << sigma << " must be finite and >= 0";
    throw std::invalid_argument(os.str());
  }
  FcnSample out = sample;
  if (sigma == 0.0) return out;
  for (Eigen::Index i = 0; i < out.input.size(); ++i) {
    const double x = out.input.data()[i] + sigma * StandardNormal(rng);
    out.input.data()[i] = static_cast<float>(std::clamp(x, 0.0, 1.0));
  }
  return out;
}

void AugmentationConfig::Validate() const {
  std::ostringstream os;
  if (!(flip_probability >= 0.0 && flip_probability <= 1.0)) {
    os << "flip_probability = " << flip_probability << " must be in [0, 1]";
  } else if (!(std::isfinite(max_rotation_rad) && max_rotation_rad >= 0.0)) {
    os << "max_rotation_rad = " << max_rotation_rad << " must be finite and >= 0";
  } else if (!(std::isfinite(min_zoom) && std::isfinite(max_zoom) && min_zoom > 0.0 &&
               min_zoom <= max_zoom)) {
    os << "min_zoom = " << min_zoom << ", max_zoom = " << max_zoom
       << ": need 0 < min_zoom <= max_zoom";
  } else if (!(std::isfinite(depth_noise_sigma) && depth_noise_sigma >= 0.0)) {
    os << "depth_noise_sigma = " << depth_noise_sigma << " must be finite and >= 0";
  } else {
    return;
  }
  throw std::invalid_argument("AugmentationConfig: " + os.str());
}

Augmenter::Augmenter(const AugmentationConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed) {
  config_.Validate();
}

FcnSample Augmenter::operator()(const FcnSample& sample) {
  // Draw every random number each time, used or not, so one setting does not shift the others.
  const bool flip = Uniform01(rng_) < config_.flip_probability;
  const double quarter = static_cast<double>(rng_() % 4);
  const double angle = config_.rotations_multiple_of_90
                           ? quarter * 0.5 * kPi
                           : Uniform(rng_, -config_.max_rotation_rad, config_.max_rotation_rad);
  const double zoom = Uniform(rng_, config_.min_zoom, config_.max_zoom);
  const int S = CheckSample(sample, "Augmenter");
  // Flip, rotation and zoom compose into one similarity about the centre: one resampling, not
  // three (faster, and the input is interpolated once).
  FcnSample s = (flip || angle != 0.0 || zoom != 1.0)
                    ? Transform(sample, AboutCenter(S, zoom, angle, flip))
                    : sample;
  if (config_.depth_noise_sigma > 0.0) s = AddDepthNoise(s, config_.depth_noise_sigma, rng_);
  return s;
}

std::vector<FcnSample> Augmenter::Expand(const std::vector<FcnSample>& samples, int copies) {
  if (copies < 0) {
    throw std::invalid_argument("Augmenter::Expand: copies = " + std::to_string(copies) +
                                " must be >= 0");
  }
  std::vector<FcnSample> out = samples;
  out.reserve(samples.size() * (1 + copies));
  for (const FcnSample& s : samples) {
    for (int k = 0; k < copies; ++k) out.push_back((*this)(s));
  }
  return out;
}

}  // namespace tracepick::perception
