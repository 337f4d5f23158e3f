#include "tracepick/perception/labels/preprocessing.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/photo.hpp>

namespace tracepick::perception {

CropWindow CropWindow::CenteredAt(double u, double v, int size) {
  if (size < 1 || !std::isfinite(u) || !std::isfinite(v)) {
    std::ostringstream os;
    os << "CropWindow::CenteredAt: centre (" << u << ", " << v << ") must be finite and size "
       << size << " >= 1";
    throw std::invalid_argument(os.str());
  }
  return {static_cast<int>(std::lround(u)) - size / 2, static_cast<int>(std::lround(v)) - size / 2,
          size};
}

Eigen::Vector2d CropWindow::ToCrop(const Eigen::Vector2d& uv_full) const {
  return uv_full - Eigen::Vector2d(u0, v0);
}

Eigen::Vector2d CropWindow::ToFull(const Eigen::Vector2d& uv_crop) const {
  return uv_crop + Eigen::Vector2d(u0, v0);
}

DepthImage CropDepth(const DepthImage& depth, const CropWindow& w) {
  if (w.size < 1) {
    std::ostringstream os;
    os << "CropDepth: crop size " << w.size << " must be >= 1";
    throw std::invalid_argument(os.str());
  }
  DepthImage out(w.size, w.size, 0.0f);
  // The part of the window inside the image; the rest stays 0 (invalid).
  const int u_begin = std::max(0, w.u0), u_end = std::min(depth.width(), w.u0 + w.size);
  const int v_begin = std::max(0, w.v0), v_end = std::min(depth.height(), w.v0 + w.size);
  if (u_begin < u_end && v_begin < v_end) {
    out.mutable_data().block(v_begin - w.v0, u_begin - w.u0, v_end - v_begin, u_end - u_begin) =
        depth.data().block(v_begin, u_begin, v_end - v_begin, u_end - u_begin);
  }
  return out;
}

void PreprocessConfig::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("PreprocessConfig: " + what);
  };
  std::ostringstream os;
  if (crop_size < 1) { os << "crop_size = " << crop_size << " must be >= 1"; fail(os.str()); }
  if (!(std::isfinite(near_m) && std::isfinite(far_m) && near_m >= 0.0 && near_m < far_m)) {
    os << "near_m = " << near_m << ", far_m = " << far_m << ": need 0 <= near < far";
    fail(os.str());
  }
  if (!(std::isfinite(span_m) && span_m > 0.0)) {
    os << "span_m = " << span_m << " must be positive";
    fail(os.str());
  }
  if (!(std::isfinite(inpaint_radius_px) && inpaint_radius_px >= 1.0)) {
    os << "inpaint_radius_px = " << inpaint_radius_px << " must be >= 1";
    fail(os.str());
  }
}

namespace {
// The shortest decimal that reads back as the same double (0.2, not 0.20000000000000001).
std::string Shortest(double x) {
  for (int precision = 6; precision < 17; ++precision) {
    std::ostringstream os;
    os.precision(precision);
    os << x;
    if (std::stod(os.str()) == x) return os.str();
  }
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}
}  // namespace

std::string PreprocessConfig::ToString() const {
  std::ostringstream os;
  os << "crop=" << crop_size << " norm="
     << (normalization == DepthNormalization::kFixedRange ? "fixed_range" : "crop_centered")
     << " near=" << Shortest(near_m) << " far=" << Shortest(far_m) << " span=" << Shortest(span_m)
     << " holes="
     << (holes == HoleFilling::kInpaint ? "inpaint" : holes == HoleFilling::kNearest ? "nearest" : "zero")
     << " radius=" << Shortest(inpaint_radius_px);
  return os.str();
}

PreprocessConfig PreprocessConfig::Parse(const std::string& text) {
  PreprocessConfig c;
  std::istringstream is(text);
  std::string token;
  while (is >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos) {
      throw std::invalid_argument("PreprocessConfig::Parse: token '" + token +
                                  "' is not key=value (in '" + text + "')");
    }
    const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
    try {
      if (key == "crop") {
        size_t n = 0;
        c.crop_size = std::stoi(value, &n);
        if (n != value.size()) throw std::invalid_argument("trailing characters");
      } else if (key == "norm") {
        if (value == "fixed_range") c.normalization = DepthNormalization::kFixedRange;
        else if (value == "crop_centered") c.normalization = DepthNormalization::kCropCentered;
        else throw std::invalid_argument("expected fixed_range or crop_centered");
      } else if (key == "holes") {
        if (value == "inpaint") c.holes = HoleFilling::kInpaint;
        else if (value == "nearest") c.holes = HoleFilling::kNearest;
        else if (value == "zero") c.holes = HoleFilling::kZero;
        else throw std::invalid_argument("expected inpaint, nearest or zero");
      } else if (key == "near" || key == "far" || key == "span" || key == "radius") {
        size_t n = 0;
        const double x = std::stod(value, &n);
        if (n != value.size()) throw std::invalid_argument("trailing characters");
        (key == "near" ? c.near_m : key == "far" ? c.far_m : key == "span" ? c.span_m
                                                                          : c.inpaint_radius_px) = x;
      } else {
        throw std::invalid_argument("unknown key");
      }
    } catch (const std::exception& e) {
      throw std::invalid_argument("PreprocessConfig::Parse: token '" + token + "': " + e.what());
    }
  }
  c.Validate();
  return c;
}

bool PreprocessConfig::operator==(const PreprocessConfig& o) const {
  return crop_size == o.crop_size && normalization == o.normalization && near_m == o.near_m &&
         far_m == o.far_m && span_m == o.span_m && holes == o.holes &&
         inpaint_radius_px == o.inpaint_radius_px;
}

FloatImage InpaintHoles(
    const FloatImage& image,
    const Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& invalid,
    double radius_px) {
  if (image.rows() != invalid.rows() || image.cols() != invalid.cols()) {
    std::ostringstream os;
    os << "InpaintHoles: image " << image.cols() << " x " << image.rows() << " and mask "
       << invalid.cols() << " x " << invalid.rows() << " differ in size";
    throw std::invalid_argument(os.str());
  }
  if (!invalid.any() || image.size() == 0) return image;
  // cv::inpaint on CV_32F gives values outside the data's range here (OpenCV 4.6: 0.5 everywhere
  // around a hole came back as 2.2), while 16-bit works: inpaint a 16-bit copy of the
  // normalized [0, 1] image (quantization 1.5e-5, far below depth noise).
  const int rows = static_cast<int>(image.rows()), cols = static_cast<int>(image.cols());
  cv::Mat src(rows, cols, CV_16UC1);
  cv::Mat mask(rows, cols, CV_8UC1);
  for (int v = 0; v < rows; ++v) {
    for (int u = 0; u < cols; ++u) {
      const float x = std::clamp(image(v, u), 0.0f, 1.0f);
      src.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::lround(x * 65535.0f));
      mask.at<std::uint8_t>(v, u) = invalid(v, u) ? 255 : 0;
    }
  }
  cv::Mat dst;
  cv::inpaint(src, mask, dst, radius_px, cv::INPAINT_TELEA);
  FloatImage out = image;
  for (int v = 0; v < rows; ++v) {
    for (int u = 0; u < cols; ++u) {
      if (invalid(v, u)) out(v, u) = dst.at<std::uint16_t>(v, u) / 65535.0f;
    }
  }
  return out;
}

FloatImage FillHolesFromNeighbours(
    const FloatImage& image,
    const Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& invalid) {
  if (image.rows() != invalid.rows() || image.cols() != invalid.cols()) {
    std::ostringstream os;
    os << "FillHolesFromNeighbours: image " << image.cols() << " x " << image.rows()
       << " and mask " << invalid.cols() << " x " << invalid.rows() << " differ in size";
    throw std::invalid_argument(os.str());
  }
  const int rows = static_cast<int>(image.rows()), cols = static_cast<int>(image.cols());
  FloatImage out = image;
  // filled(v, u): valid from the start or filled in an earlier ring.
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> filled = !invalid.array();
  if (!filled.any()) {
    throw std::invalid_argument("FillHolesFromNeighbours: no valid pixel to fill from");
  }
  std::vector<std::pair<int, int>> ring, next;
  auto is_hole_next_to_filled = [&](int v, int u) {
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) {
        const int y = v + dv, x = u + du;
        if ((dv || du) && y >= 0 && x >= 0 && y < rows && x < cols && filled(y, x)) return true;
      }
    return false;
  };
  for (int v = 0; v < rows; ++v)
    for (int u = 0; u < cols; ++u)
      if (!filled(v, u) && is_hole_next_to_filled(v, u)) ring.emplace_back(v, u);
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> queued = filled;
  for (const auto& [v, u] : ring) queued(v, u) = true;
  while (!ring.empty()) {
    // Compute the whole ring from earlier rings first, then mark it filled.
    std::vector<float> values(ring.size());
    for (size_t i = 0; i < ring.size(); ++i) {
      const auto [v, u] = ring[i];
      double sum = 0.0;
      int n = 0;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int y = v + dv, x = u + du;
          if (y >= 0 && x >= 0 && y < rows && x < cols && filled(y, x)) {
            sum += out(y, x);
            ++n;
          }
        }
      values[i] = static_cast<float>(sum / n);
    }
    next.clear();
    for (size_t i = 0; i < ring.size(); ++i) {
      const auto [v, u] = ring[i];
      out(v, u) = values[i];
      filled(v, u) = true;
    }
    for (const auto& [v, u] : ring) {
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int y = v + dv, x = u + du;
          if (y >= 0 && x >= 0 && y < rows && x < cols && !queued(y, x)) {
            queued(y, x) = true;
            next.emplace_back(y, x);
          }
        }
    }
    ring.swap(next);
  }
  return out;
}

FloatImage NormalizeDepth(const DepthImage& crop, const PreprocessConfig& config) {
  config.Validate();
  const int w = crop.width(), h = crop.height();
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> invalid(h, w);
  std::vector<float> valid;
  valid.reserve(static_cast<size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      invalid(v, u) = !crop.IsValid(u, v);
      if (!invalid(v, u)) valid.push_back(crop(u, v));
    }
  }
  if (valid.empty()) {
    std::ostringstream os;
    os << "NormalizeDepth: the " << w << " x " << h
       << " crop holds no valid depth (all 0): nothing to normalize";
    throw std::runtime_error(os.str());
  }
  double offset, scale;  // value = (z - offset) * scale
  if (config.normalization == DepthNormalization::kFixedRange) {
    offset = config.near_m;
    scale = 1.0 / (config.far_m - config.near_m);
  } else {
    const size_t mid = valid.size() / 2;
    std::nth_element(valid.begin(), valid.begin() + mid, valid.end());
    double median = valid[mid];
    if (valid.size() % 2 == 0) {
      const float lower = *std::max_element(valid.begin(), valid.begin() + mid);
      median = 0.5 * (median + lower);
    }
    offset = median - 0.5 * config.span_m;
    scale = 1.0 / config.span_m;
  }
  FloatImage out(h, w);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      out(v, u) = invalid(v, u) ? 0.0f
                                : static_cast<float>(std::clamp((crop(u, v) - offset) * scale,
                                                                0.0, 1.0));
    }
  }
  if (config.holes == HoleFilling::kInpaint) {
    out = InpaintHoles(out, invalid, config.inpaint_radius_px);
  } else if (config.holes == HoleFilling::kNearest) {
    out = FillHolesFromNeighbours(out, invalid);
  }
  return out;
}

FloatImage PreprocessDepth(const DepthImage& depth, const CropWindow& window,
                           const PreprocessConfig& config) {
  if (window.size != config.crop_size) {
    std::ostringstream os;
    os << "PreprocessDepth: window size " << window.size << " differs from crop_size "
       << config.crop_size;
    throw std::invalid_argument(os.str());
  }
  return NormalizeDepth(CropDepth(depth, window), config);
}

}  // namespace tracepick::perception
