#pragma once

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::pick {

/// The robot with one vacuum cup mounted: `model` without the collision shapes of the other
/// cups (those whose names plants::PadOfCollision gives another pad; the tube, the fingers and
/// every other shape stay). A model with all cups is their envelope, which is right for moves
/// whose cup is not known (the jaw's, the camera's); a suction plan is checked with its own cup,
/// so the 10 mm cup goes 10 mm nearer a bin wall than the 30 mm one would. A model without named
/// cups comes back unchanged.
motion::RobotModel MountedPadModel(const motion::RobotModel& model, plants::PadSize pad);

}  // namespace tracepick::pick
