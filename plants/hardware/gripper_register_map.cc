#include "tracepick/plants/hardware/gripper_register_map.h"

#include <map>
#include <stdexcept>

namespace tracepick::hardware {

std::vector<int> GripperRegisterMap::GoalAddresses() const {
  std::vector<int> a{inside_grip, outside_grip, speed_mm_s, force_n, distance_mm, activate_module, module_strength, pad};
  if (goal_sequence >= 0) a.push_back(goal_sequence);
  return a;
}

void GripperRegisterMap::Validate() const {
  auto check_set = [](const std::vector<std::pair<const char*, int>>& fields, const char* group) {
    std::map<int, const char*> used;
    for (const auto& [name, address] : fields) {
      if (address < 0) continue;
      if (address > 65535)
        throw std::invalid_argument(std::string("gripper register map: ") + group + " field '" + name + "' address " +
                                    std::to_string(address) + " is outside 0-65535");
      if (auto [it, fresh] = used.emplace(address, name); !fresh)
        throw std::invalid_argument(std::string("gripper register map: ") + group + " fields '" + it->second +
                                    "' and '" + name + "' share address " + std::to_string(address));
    }
  };
  for (const auto& [name, address] : std::vector<std::pair<const char*, int>>{
           {"inside_grip", inside_grip}, {"outside_grip", outside_grip}, {"speed_mm_s", speed_mm_s},
           {"force_n", force_n}, {"distance_mm", distance_mm}, {"activate_module", activate_module},
           {"module_strength", module_strength}, {"pad", pad}})
    if (address < 0)
      throw std::invalid_argument(std::string("gripper register map: goal field '") + name + "' needs an address, got " +
                                  std::to_string(address));
  check_set({{"inside_grip", inside_grip}, {"outside_grip", outside_grip}, {"speed_mm_s", speed_mm_s},
             {"force_n", force_n}, {"distance_mm", distance_mm}, {"activate_module", activate_module},
             {"module_strength", module_strength}, {"pad", pad}, {"goal_sequence", goal_sequence}},
            "goal");
  check_set({{"jaw_width", jaw_width.address}, {"jaw_force", jaw_force.address},
             {"vacuum_level", vacuum_level.address}, {"object_detected", object_detected.address}},
            "status");
  for (const auto& [name, r] : std::vector<std::pair<const char*, StatusRegister>>{
           {"jaw_width", jaw_width}, {"jaw_force", jaw_force}, {"vacuum_level", vacuum_level}, {"object_detected", object_detected}})
    if (r.address >= 0 && !(r.scale != 0))
      throw std::invalid_argument(std::string("gripper register map: status field '") + name + "' has scale 0");
  if (!(sealed_off <= sealed_on))
    throw std::invalid_argument("gripper register map: sealed_off " + std::to_string(sealed_off) +
                                " must not exceed sealed_on " + std::to_string(sealed_on));
}

}  // namespace tracepick::hardware
