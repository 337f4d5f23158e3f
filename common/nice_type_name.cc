#include "tracepick/common/nice_type_name.h"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>

namespace tracepick {
namespace {

void ReplaceAll(std::string* text, const std::string& from, const std::string& to) {
  for (size_t pos = text->find(from); pos != std::string::npos; pos = text->find(from, pos + to.size())) {
    text->replace(pos, from.size(), to);
  }
}

}  // namespace

std::string NiceTypeName(const std::type_info& info) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> demangled(
      abi::__cxa_demangle(info.name(), nullptr, nullptr, &status), std::free);
  std::string name = (status == 0 && demangled) ? demangled.get() : info.name();
  // The spellings users write, not the ones the ABI produces.
  ReplaceAll(&name, "std::__cxx11::", "std::");
  ReplaceAll(&name, "std::basic_string<char, std::char_traits<char>, std::allocator<char> >", "std::string");
  ReplaceAll(&name, "Eigen::Matrix<double, -1, 1, 0, -1, 1>", "Eigen::VectorXd");
  ReplaceAll(&name, "Eigen::Matrix<double, -1, -1, 0, -1, -1>", "Eigen::MatrixXd");
  return name;
}

}  // namespace tracepick
