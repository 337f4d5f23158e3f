#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tracepick::systems {

/// Samples of a vector signal over time: times (seconds) and one column of `size()` values per
/// sample. Storage grows geometrically (and starts with room for kInitialCapacity samples), so
/// appending one sample per simulator step costs amortized O(size) without a reallocation per
/// sample. The views returned by sample() and data() stay valid until the next Append or Clear.
class VectorLog {
 public:
  static constexpr int kInitialCapacity = 1024;

  /// A log of vectors of `size` elements (>= 0; std::logic_error otherwise).
  explicit VectorLog(int size = 0);

  int size() const { return size_; }
  int num_samples() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times() const { return times_; }
  /// Sample i (0 <= i < num_samples(), checked: std::logic_error).
  Eigen::Map<const Eigen::VectorXd> sample(int i) const;
  /// All samples as a size() x num_samples() matrix (column j is sample j), without a copy;
  /// assign it to an Eigen::MatrixXd to keep it.
  Eigen::Map<const Eigen::MatrixXd> data() const;

  /// Appends `value` at `time`; throws std::logic_error if value.size() != size().
  void Append(double time, const Eigen::Ref<const Eigen::VectorXd>& value);
  /// Room for `num_samples` samples in total.
  void Reserve(int num_samples);
  /// Removes every sample, keeping the capacity.
  void Clear();

  /// CSV text: a header "time,<names>" then one line per sample, numbers with full precision
  /// (they read back exactly). `names` must be empty (names "x0", "x1", ...) or have size()
  /// entries (std::logic_error otherwise). The stream's formatting is left as it was.
  void WriteCsv(std::ostream& out, const std::vector<std::string>& names = {}) const;

 private:
  int size_;
  std::vector<double> times_;
  std::vector<double> values_;  // column-major: sample j is values_[j * size_ .. (j + 1) * size_)
};

}  // namespace tracepick::systems
