#pragma once

#include <string>

#include <Eigen/Core>

#include "tracepick/perception/color_image.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/float_image.h"

namespace tracepick::perception {

/// Image files (OpenCV behind this interface). Every error is a std::runtime_error whose message
/// names the file and what is wrong with it.
///
/// Depth on disk, two formats:
/// - 16-bit PNG of unsigned millimetres, the RealSense Z16 convention (depth scale 0.001 m per
///   unit; pass another scale for cameras that differ). 0 = no measurement. Writing rounds to the
///   nearest unit, so a round trip is exact to +-scale/2 (0.5 mm; a depth below 0.5 mm becomes
///   0 = invalid); depths above 65535 units (65.535 m at 1 mm) are refused rather than clipped.
/// - float32 .npy (NumPy format 1.0, little endian, C order, shape (height, width), metres):
///   lossless, and what the thesis's Python pipeline fed to PyTorch (`numpy.load` reads it).
///   We chose .npy over 32-bit TIFF because it is trivially read by NumPy and has no
///   reader-dependent float TIFF quirks.
/// ReadDepth / WriteDepth pick the format from the extension (.png or .npy).
DepthImage ReadDepthPng(const std::string& path, double scale_m = 0.001);
void WriteDepthPng(const DepthImage& depth, const std::string& path, double scale_m = 0.001);
DepthImage ReadDepthNpy(const std::string& path);
void WriteDepthNpy(const DepthImage& depth, const std::string& path);
DepthImage ReadDepth(const std::string& path);
void WriteDepth(const DepthImage& depth, const std::string& path);

/// (width, height) of a depth file from its header only (PNG IHDR or NPY header), without
/// decoding the pixels: cheap checks over a large dataset. Throws like ReadDepth.
Eigen::Vector2i ReadDepthImageSize(const std::string& path);

/// A float image as float32 .npy (same layout as depth; any finite values).
FloatImage ReadFloatImageNpy(const std::string& path);
void WriteFloatImageNpy(const FloatImage& image, const std::string& path);

/// 8-bit color PNG (or any format OpenCV reads; gray images are expanded to RGB).
ColorImage ReadColorImage(const std::string& path);
/// Writes a PNG (the extension decides the format, as cv::imwrite).
void WriteColorImage(const ColorImage& image, const std::string& path);

/// For inspection: writes `image` as an 8-bit gray PNG mapping [lo, hi] to [0, 255] (clamped).
/// Throws std::invalid_argument unless lo < hi.
void WriteFloatImagePng(const FloatImage& image, const std::string& path, float lo = 0.0f,
                        float hi = 1.0f);

}  // namespace tracepick::perception
