#include "tracepick/systems/motion/kinematics/dh_parameters.h"

namespace tracepick::motion {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

// UR convention: alpha = (pi/2, 0, 0, pi/2, -pi/2, 0); a1 = a4 = a5 = a6 = 0; d2 = d3 = 0.
DhParameters MakeUr(const char* name, double d1, double a2, double a3, double d4, double d5, double d6) {
  DhParameters dh;
  dh.name = name;
  dh.a = {0.0, a2, a3, 0.0, 0.0, 0.0};
  dh.d = {d1, 0.0, 0.0, d4, d5, d6};
  dh.alpha = {kHalfPi, 0.0, 0.0, kHalfPi, -kHalfPi, 0.0};
  return dh;
}

}  // namespace

// Sources: ros-industrial/universal_robot ur_kinematics/src/ur_kin.cpp (UR10_PARAMS,
// UR10e_PARAMS); UR's "DH parameters for calculations of kinematics and dynamics" page (UR10e,
// whose values the ROS description files round to 3 digits: use these).
DhParameters DhParameters::Ur10() { return MakeUr("ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922); }

DhParameters DhParameters::Ur10e() { return MakeUr("ur10e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655); }

bool DhParameters::has_calibration() const {
  for (int i = 0; i < 6; ++i) {
    if (delta_a[i] != 0.0 || delta_d[i] != 0.0 || delta_theta[i] != 0.0 || delta_alpha[i] != 0.0) return true;
  }
  return false;
}

DhParameters DhParameters::Nominal() const {
  DhParameters nominal = *this;
  nominal.delta_a = {};
  nominal.delta_d = {};
  nominal.delta_theta = {};
  nominal.delta_alpha = {};
  return nominal;
}

}  // namespace tracepick::motion
