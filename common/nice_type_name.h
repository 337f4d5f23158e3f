#pragma once

#include <string>
#include <typeinfo>

namespace tracepick {

/// Human-readable (demangled) name of a C++ type, e.g. "Eigen::Matrix<double, -1, 1, 0, -1, 1>"
/// is shortened to "Eigen::VectorXd" and "std::__cxx11::basic_string<...>" to "std::string".
/// Used in every error message that talks about types.
std::string NiceTypeName(const std::type_info& info);

template <typename T>
std::string NiceTypeName() {
  return NiceTypeName(typeid(T));
}

}  // namespace tracepick
