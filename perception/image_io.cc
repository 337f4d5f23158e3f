#include "tracepick/perception/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace tracepick::perception {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

std::string Extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

void CheckScale(const std::string& path, double scale_m) {
  if (!(std::isfinite(scale_m) && scale_m > 0.0)) {
    std::ostringstream os;
    os << "depth scale " << scale_m << " m per unit must be positive and finite";
    Fail(path, os.str());
  }
}

void WriteMat(const cv::Mat& m, const std::string& path) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, m);
  } catch (const cv::Exception& e) {
    Fail(path, std::string("cannot write image: ") + e.what());
  }
  if (!ok) Fail(path, "cannot write image (missing folder or unsupported extension?)");
}

cv::Mat ReadMat(const std::string& path, int flags) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) Fail(path, "cannot open file (missing or unreadable)");
  cv::Mat m;
  try {
    m = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    Fail(path, std::string("cannot decode image: ") + e.what());
  }
  if (m.empty()) Fail(path, "cannot decode image (not an image file or corrupt)");
  return m;
}

// --- NPY (format 1.0/2.0): magic, version, header length, Python dict literal, data. ---

struct NpyHeader {
  std::string descr;
  int rows{0}, cols{0};
  size_t data_offset{0};
};

NpyHeader ParseNpyHeader(std::istream& in, const std::string& path) {
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, "\x93NUMPY", 6) != 0) {
    Fail(path, "not a NumPy .npy file (bad magic)");
  }
  const int major = static_cast<unsigned char>(magic[6]);
  size_t header_len = 0;
  size_t prefix = 0;
  if (major == 1) {
    unsigned char b[2];
    if (!in.read(reinterpret_cast<char*>(b), 2)) Fail(path, "truncated .npy header");
    header_len = b[0] | (b[1] << 8);
    prefix = 10;
  } else if (major == 2 || major == 3) {
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4)) Fail(path, "truncated .npy header");
    header_len = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<size_t>(b[3]) << 24);
    prefix = 12;
  } else {
    Fail(path, "unsupported .npy version " + std::to_string(major));
  }
  std::string header(header_len, '\0');
  if (!in.read(&header[0], static_cast<std::streamsize>(header_len))) {
    Fail(path, "truncated .npy header");
  }
  NpyHeader h;
  h.data_offset = prefix + header_len;
  auto value_of = [&](const std::string& key) -> std::string {
    const auto k = header.find("'" + key + "'");
    if (k == std::string::npos) Fail(path, ".npy header lacks '" + key + "': " + header);
    const auto colon = header.find(':', k);
    return header.substr(colon + 1);
  };
  {
    std::string d = value_of("descr");
    const auto q1 = d.find('\''), q2 = d.find('\'', q1 + 1);
    h.descr = d.substr(q1 + 1, q2 - q1 - 1);
  }
  {
    std::string f = value_of("fortran_order");
    f.erase(0, f.find_first_not_of(' '));
    if (f.rfind("False", 0) != 0) Fail(path, ".npy fortran_order must be False (C order)");
  }
  {
    std::string s = value_of("shape");
    const auto open = s.find('('), close = s.find(')');
    std::string dims = s.substr(open + 1, close - open - 1);
    std::vector<long> shape;
    std::stringstream ss(dims);
    std::string item;
    while (std::getline(ss, item, ',')) {
      item.erase(0, item.find_first_not_of(' '));
      if (!item.empty()) shape.push_back(std::stol(item));
    }
    if (shape.size() != 2 || shape[0] < 1 || shape[1] < 1) {
      Fail(path, ".npy shape (" + dims + ") must be (height, width) with both >= 1");
    }
    h.rows = static_cast<int>(shape[0]);
    h.cols = static_cast<int>(shape[1]);
  }
  return h;
}

FloatImage ReadNpy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot open file (missing or unreadable)");
  const NpyHeader h = ParseNpyHeader(in, path);
  const size_t n = static_cast<size_t>(h.rows) * h.cols;
  FloatImage img(h.rows, h.cols);
  if (h.descr == "<f4") {
    if (!in.read(reinterpret_cast<char*>(img.data()), static_cast<std::streamsize>(n * 4))) {
      Fail(path, "truncated .npy data");
    }
  } else if (h.descr == "<f8") {
    std::vector<double> buf(n);
    if (!in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n * 8))) {
      Fail(path, "truncated .npy data");
    }
    for (size_t i = 0; i < n; ++i) img.data()[i] = static_cast<float>(buf[i]);
  } else {
    Fail(path, ".npy dtype '" + h.descr + "' is not supported (use float32 '<f4' or '<f8')");
  }
  return img;
}

void WriteNpy(const FloatImage& img, const std::string& path) {
  std::ostringstream dict;
  dict << "{'descr': '<f4', 'fortran_order': False, 'shape': (" << img.rows() << ", "
       << img.cols() << "), }";
  std::string header = dict.str();
  // Pad so that magic + version + length + header is a multiple of 64, ending in '\n'.
  const size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) Fail(path, "cannot open for writing");
  const unsigned char pre[10] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0,
                                 static_cast<unsigned char>(header.size() & 0xff),
                                 static_cast<unsigned char>(header.size() >> 8)};
  out.write(reinterpret_cast<const char*>(pre), 10);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(img.data()),
            static_cast<std::streamsize>(img.size() * sizeof(float)));
  if (!out) Fail(path, "write failed");
}

}  // namespace

DepthImage ReadDepthPng(const std::string& path, double scale_m) {
  CheckScale(path, scale_m);
  const cv::Mat m = ReadMat(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (m.type() != CV_16UC1) {
    Fail(path, "depth PNG must be 16-bit single channel (Z16), got OpenCV type " +
                   cv::typeToString(m.type()));
  }
  DepthImage d(m.cols, m.rows);
  auto& data = d.mutable_data();
  for (int v = 0; v < m.rows; ++v) {
    const auto* row = m.ptr<std::uint16_t>(v);
    for (int u = 0; u < m.cols; ++u) data(v, u) = static_cast<float>(row[u] * scale_m);
  }
  return d;
}

void WriteDepthPng(const DepthImage& depth, const std::string& path, double scale_m) {
  CheckScale(path, scale_m);
  cv::Mat m(depth.height(), depth.width(), CV_16UC1);
  for (int v = 0; v < depth.height(); ++v) {
    auto* row = m.ptr<std::uint16_t>(v);
    for (int u = 0; u < depth.width(); ++u) {
      const double units = depth.IsValid(u, v) ? std::round(depth(u, v) / scale_m) : 0.0;
      if (units > 65535.0) {
        std::ostringstream os;
        os << "depth " << depth(u, v) << " m at pixel (" << u << ", " << v
           << ") exceeds the 16-bit range (" << 65535.0 * scale_m << " m at " << scale_m
           << " m per unit)";
        Fail(path, os.str());
      }
      row[u] = static_cast<std::uint16_t>(units);
    }
  }
  WriteMat(m, path);
}

DepthImage ReadDepthNpy(const std::string& path) {
  FloatImage img = ReadNpy(path);
  for (Eigen::Index v = 0; v < img.rows(); ++v) {
    for (Eigen::Index u = 0; u < img.cols(); ++u) {
      const float z = img(v, u);
      if (!std::isfinite(z) || z < 0.0f) {
        std::ostringstream os;
        os << "depth " << z << " at pixel (" << u << ", " << v
           << ") is not a finite depth >= 0 (0 = no measurement)";
        Fail(path, os.str());
      }
    }
  }
  return DepthImage(std::move(img));
}

void WriteDepthNpy(const DepthImage& depth, const std::string& path) { WriteNpy(depth.data(), path); }

DepthImage ReadDepth(const std::string& path) {
  const std::string e = Extension(path);
  if (e == ".png") return ReadDepthPng(path);
  if (e == ".npy") return ReadDepthNpy(path);
  Fail(path, "unknown depth file extension '" + e + "' (use .png or .npy)");
}

void WriteDepth(const DepthImage& depth, const std::string& path) {
  const std::string e = Extension(path);
  if (e == ".png") return WriteDepthPng(depth, path);
  if (e == ".npy") return WriteDepthNpy(depth, path);
  Fail(path, "unknown depth file extension '" + e + "' (use .png or .npy)");
}

Eigen::Vector2i ReadDepthImageSize(const std::string& path) {
  const std::string e = Extension(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot open file (missing or unreadable)");
  if (e == ".npy") {
    const NpyHeader h = ParseNpyHeader(in, path);
    return {h.cols, h.rows};
  }
  if (e == ".png") {
    unsigned char b[24];
    if (!in.read(reinterpret_cast<char*>(b), 24) ||
        std::memcmp(b, "\x89PNG\r\n\x1a\n", 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) {
      Fail(path, "not a PNG file (bad signature)");
    }
    auto be32 = [&](int o) {
      return static_cast<int>((b[o] << 24) | (b[o + 1] << 16) | (b[o + 2] << 8) | b[o + 3]);
    };
    return {be32(16), be32(20)};
  }
  Fail(path, "unknown depth file extension '" + e + "' (use .png or .npy)");
}

FloatImage ReadFloatImageNpy(const std::string& path) {
  FloatImage img = ReadNpy(path);
  if (!img.allFinite()) Fail(path, "float image holds non-finite values");
  return img;
}

void WriteFloatImageNpy(const FloatImage& image, const std::string& path) {
  if (image.size() == 0) Fail(path, "cannot write an empty float image");
  WriteNpy(image, path);
}

ColorImage ReadColorImage(const std::string& path) {
  const cv::Mat m = ReadMat(path, cv::IMREAD_COLOR);  // 8-bit BGR, gray expanded
  ColorImage img(m.cols, m.rows);
  auto& data = img.mutable_data();
  for (int v = 0; v < m.rows; ++v) {
    const auto* row = m.ptr<cv::Vec3b>(v);
    for (int u = 0; u < m.cols; ++u) {
      std::uint8_t* p = &data[3 * (static_cast<size_t>(v) * m.cols + u)];
      p[0] = row[u][2];
      p[1] = row[u][1];
      p[2] = row[u][0];
    }
  }
  return img;
}

void WriteColorImage(const ColorImage& image, const std::string& path) {
  cv::Mat m(image.height(), image.width(), CV_8UC3);
  for (int v = 0; v < image.height(); ++v) {
    auto* row = m.ptr<cv::Vec3b>(v);
    for (int u = 0; u < image.width(); ++u) {
      const Rgb c = image(u, v);
      row[u] = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  WriteMat(m, path);
}

void WriteFloatImagePng(const FloatImage& image, const std::string& path, float lo, float hi) {
  if (!(lo < hi)) {
    std::ostringstream os;
    os << path << ": WriteFloatImagePng: range [" << lo << ", " << hi << "] needs lo < hi";
    throw std::invalid_argument(os.str());
  }
  if (image.size() == 0) Fail(path, "cannot write an empty float image");
  cv::Mat m(static_cast<int>(image.rows()), static_cast<int>(image.cols()), CV_8UC1);
  for (int v = 0; v < m.rows; ++v) {
    for (int u = 0; u < m.cols; ++u) {
      const float x = image(v, u);
      const float t = std::isfinite(x) ? std::clamp((x - lo) / (hi - lo), 0.0f, 1.0f) : 0.0f;
      m.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(std::lround(255.0f * t));
    }
  }
  WriteMat(m, path);
}

}  // namespace tracepick::perception
