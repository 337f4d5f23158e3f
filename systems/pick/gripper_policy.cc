#include "tracepick/systems/pick/gripper_policy.h"

#include <stdexcept>

namespace tracepick::pick {

const char* to_string(GripperPolicy policy) {
  switch (policy) {
    case GripperPolicy::kSuctionOnly: return "suction-only";
    case GripperPolicy::kJawOnly: return "jaw-only";
    case GripperPolicy::kBestQuality: return "best-quality";
  }
  return "?";
}

GripperPolicy ParseGripperPolicy(const std::string& text) {
  if (text == "suction-only") return GripperPolicy::kSuctionOnly;
  if (text == "jaw-only") return GripperPolicy::kJawOnly;
  if (text == "best-quality") return GripperPolicy::kBestQuality;
  throw std::invalid_argument("unknown gripper policy '" + text + "' (choose suction-only, jaw-only or best-quality)");
}

const char* to_string(PadPolicy policy) {
  switch (policy) {
    case PadPolicy::kAuto: return "auto";
    case PadPolicy::kLarge: return "L";
    case PadPolicy::kMedium: return "M";
    case PadPolicy::kSmall: return "S";
  }
  return "?";
}

PadPolicy ParsePadPolicy(const std::string& text) {
  if (text == "auto") return PadPolicy::kAuto;
  if (text == "L" || text == "large") return PadPolicy::kLarge;
  if (text == "M" || text == "medium") return PadPolicy::kMedium;
  if (text == "S" || text == "small") return PadPolicy::kSmall;
  throw std::invalid_argument("unknown pad size '" + text + "' (choose auto, L, M or S)");
}

}  // namespace tracepick::pick
