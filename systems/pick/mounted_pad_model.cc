#include "tracepick/systems/pick/mounted_pad_model.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

namespace tracepick::pick {

motion::RobotModel MountedPadModel(const motion::RobotModel& model, plants::PadSize pad) {
  std::vector<motion::RobotLink> links = model.links();
  for (motion::RobotLink& link : links) {
    const auto other_cup = [pad](const motion::Shape& shape) {
      const std::optional<plants::PadSize> cup = plants::PadOfCollision(shape.name);
      return cup && *cup != pad;
    };
    link.collisions.erase(std::remove_if(link.collisions.begin(), link.collisions.end(), other_cup),
                          link.collisions.end());
  }
  return motion::RobotModel(model.name(), std::move(links), model.joints());
}

}  // namespace tracepick::pick
