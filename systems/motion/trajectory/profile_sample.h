#pragma once

namespace tracepick::motion {

/// The state of one coordinate of a 1-D motion profile at one time, in the profile's units
/// (rad, rad/s, rad/s², rad/s³ for a joint). Position is measured from the profile's start.
struct ProfileSample {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
  double jerk = 0.0;
};

}  // namespace tracepick::motion
