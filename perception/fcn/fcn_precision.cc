#include "tracepick/perception/fcn/fcn_precision.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tracepick::perception {

std::string FcnPrecisionName(FcnPrecision precision) {
  switch (precision) {
    case FcnPrecision::kFloat32:
      return "fp32";
    case FcnPrecision::kBFloat16:
      return "bf16";
    case FcnPrecision::kAuto:
      break;
  }
  return "auto";
}

FcnPrecision ParseFcnPrecision(const std::string& text) {
  if (text == "fp32") return FcnPrecision::kFloat32;
  if (text == "bf16") return FcnPrecision::kBFloat16;
  if (text == "auto") return FcnPrecision::kAuto;
  throw std::invalid_argument("FCN precision '" + text + "': expected 'fp32', 'bf16' or 'auto'");
}

FcnPrecision ResolveFcnPrecision(FcnPrecision precision) {
  if (precision != FcnPrecision::kAuto) return precision;
  return CpuHasFastBFloat16() ? FcnPrecision::kBFloat16 : FcnPrecision::kFloat32;
}

bool CpuHasFastBFloat16() {
  // Read once: the answer cannot change while the process runs.
  static const bool has = [] {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line)) {
      if (line.rfind("flags", 0) != 0) continue;
      std::istringstream flags(line.substr(line.find(':') + 1));
      std::string flag;
      while (flags >> flag) {
        if (flag == "avx512_bf16" || flag == "amx_bf16") return true;
      }
      return false;  // the first CPU's flags speak for all
    }
    return false;
  }();
  return has;
}

}  // namespace tracepick::perception
