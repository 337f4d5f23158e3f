#include "tracepick/perception/fcn/fcn_network.h"

#include <cmath>
#include <stdexcept>

namespace tracepick::perception {

std::vector<FloatImage> FcnNetwork::Forward(const FloatImage& input) const {
  std::vector<std::vector<FloatImage>> outputs = Forward(std::vector<FloatImage>{input});
  return std::move(outputs.front());
}

void CheckFcnInputs(const std::vector<FloatImage>& inputs, const std::string& who) {
  if (inputs.empty()) throw std::invalid_argument(who + ": empty input batch");
  const auto rows = inputs.front().rows();
  const auto cols = inputs.front().cols();
  // Two 2x2 pools need at least 4 x 4; smaller crops are a caller bug, not an image.
  if (rows < 4 || cols < 4) {
    throw std::invalid_argument(who + ": input 0 is " + std::to_string(cols) + " x " + std::to_string(rows) +
                                " px, expected at least 4 x 4");
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const FloatImage& input = inputs[i];
    if (input.rows() != rows || input.cols() != cols) {
      throw std::invalid_argument(who + ": input " + std::to_string(i) + " is " + std::to_string(input.cols()) +
                                  " x " + std::to_string(input.rows()) + " px but input 0 is " +
                                  std::to_string(cols) + " x " + std::to_string(rows));
    }
    if (!input.allFinite()) {
      for (Eigen::Index v = 0; v < rows; ++v) {
        for (Eigen::Index u = 0; u < cols; ++u) {
          if (!std::isfinite(input(v, u))) {
            throw std::invalid_argument(who + ": input " + std::to_string(i) + " has a non-finite value at pixel (" +
                                        std::to_string(u) + ", " + std::to_string(v) +
                                        ") (inputs must be normalized depth with holes filled)");
          }
        }
      }
    }
  }
}

}  // namespace tracepick::perception
