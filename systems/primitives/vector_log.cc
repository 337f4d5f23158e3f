#include "tracepick/systems/primitives/vector_log.h"

#include <algorithm>
#include <ios>
#include <limits>
#include <stdexcept>

namespace tracepick::systems {

VectorLog::VectorLog(int size) : size_(size) {
  if (size < 0) throw std::logic_error("VectorLog: size must be >= 0, got " + std::to_string(size));
}

Eigen::Map<const Eigen::VectorXd> VectorLog::sample(int i) const {
  if (i < 0 || i >= num_samples()) {
    throw std::logic_error("VectorLog::sample: index " + std::to_string(i) + " is out of range; the log has " +
                           std::to_string(num_samples()) + " samples");
  }
  return Eigen::Map<const Eigen::VectorXd>(values_.data() + static_cast<size_t>(i) * size_, size_);
}

Eigen::Map<const Eigen::MatrixXd> VectorLog::data() const {
  return Eigen::Map<const Eigen::MatrixXd>(values_.data(), size_, num_samples());
}

void VectorLog::Append(double time, const Eigen::Ref<const Eigen::VectorXd>& value) {
  if (value.size() != size_) {
    throw std::logic_error("VectorLog::Append: the log holds vectors of size " + std::to_string(size_) +
                           ", got a vector of size " + std::to_string(value.size()));
  }
  if (times_.size() == times_.capacity()) {
    Reserve(std::max(kInitialCapacity, 2 * num_samples()));
  }
  times_.push_back(time);
  values_.insert(values_.end(), value.data(), value.data() + size_);
}

void VectorLog::Reserve(int num_samples) {
  if (num_samples <= 0) return;
  times_.reserve(static_cast<size_t>(num_samples));
  values_.reserve(static_cast<size_t>(num_samples) * size_);
}

void VectorLog::Clear() {
  times_.clear();
  values_.clear();
}

void VectorLog::WriteCsv(std::ostream& out, const std::vector<std::string>& names) const {
  if (!names.empty() && static_cast<int>(names.size()) != size_) {
    throw std::logic_error("VectorLog::WriteCsv: got " + std::to_string(names.size()) + " column names for a log of " +
                           std::to_string(size_) + " values per sample");
  }
  out << "time";
  for (int r = 0; r < size_; ++r) out << ',' << (names.empty() ? "x" + std::to_string(r) : names[r]);
  out << '\n';
  const std::ios_base::fmtflags flags = out.flags();
  const std::streamsize precision = out.precision();
  out.unsetf(std::ios_base::floatfield);
  out.precision(std::numeric_limits<double>::max_digits10);
  for (int j = 0; j < num_samples(); ++j) {
    out << times_[j];
    for (int r = 0; r < size_; ++r) out << ',' << values_[static_cast<size_t>(j) * size_ + r];
    out << '\n';
  }
  out.flags(flags);
  out.precision(precision);
}

}  // namespace tracepick::systems
