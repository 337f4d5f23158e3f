#pragma once

#include <Eigen/Core>

namespace tracepick::perception {

/// A single-channel float image (network inputs, label maps, quality maps): rows = height,
/// cols = width, row-major like DepthImage, pixel (u, v) = (column, row), origin top-left.
using FloatImage = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace tracepick::perception
