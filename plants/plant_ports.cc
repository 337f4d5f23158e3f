#include "tracepick/plants/plant_ports.h"

#include <stdexcept>

namespace tracepick::plants {

double PadDiameter(PadSize pad) {
  switch (pad) {
    case PadSize::kLarge: return 0.030;
    case PadSize::kMedium: return 0.010;
    case PadSize::kSmall: return 0.006;
  }
  throw std::invalid_argument("PadDiameter: unknown pad size");
}

const char* PadName(PadSize pad) {
  switch (pad) {
    case PadSize::kLarge: return "L";
    case PadSize::kMedium: return "M";
    case PadSize::kSmall: return "S";
  }
  return "?";
}

PadSize ParsePadSize(const std::string& text) {
  if (text == "L" || text == "large") return PadSize::kLarge;
  if (text == "M" || text == "medium") return PadSize::kMedium;
  if (text == "S" || text == "small") return PadSize::kSmall;
  throw std::invalid_argument("pad size '" + text + "' is not one of L, M, S");
}

std::optional<PadSize> PadOfCollision(const std::string& name) {
  if (name.size() < 5 || name.compare(0, 4, "pad_") != 0 || (name.size() > 5 && name[5] != '_')) return std::nullopt;
  switch (name[4]) {
    case 'L': return PadSize::kLarge;
    case 'M': return PadSize::kMedium;
    case 'S': return PadSize::kSmall;
    default: return std::nullopt;
  }
}

namespace {
void CheckRange(const char* field, int value, int lo, int hi, const char* unit) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string("GripperCommand.") + field + " = " + std::to_string(value) +
                                " is outside " + std::to_string(lo) + " - " + std::to_string(hi) + unit +
                                " (thesis table 4.2)");
  }
}
}  // namespace

void GripperCommand::Validate() const {
  if (inside_grip && outside_grip) {
    throw std::invalid_argument("GripperCommand: inside_grip and outside_grip are both set");
  }
  CheckRange("speed_mm_s", speed_mm_s, 2, 120, " mm/s");
  CheckRange("force_n", force_n, 1, 10, " N");
  CheckRange("distance_mm", distance_mm, 0, 40, " mm");
  CheckRange("module_strength", module_strength, 0, 255, "");
}

bool GripperCommand::operator==(const GripperCommand& o) const {
  return inside_grip == o.inside_grip && outside_grip == o.outside_grip && speed_mm_s == o.speed_mm_s &&
         force_n == o.force_n && distance_mm == o.distance_mm && activate_module == o.activate_module &&
         module_strength == o.module_strength && pad == o.pad;
}

}  // namespace tracepick::plants
