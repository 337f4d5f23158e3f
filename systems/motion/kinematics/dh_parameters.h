#pragma once

#include <array>
#include <string>

namespace tracepick::motion {

/// Standard (distal) Denavit-Hartenberg parameters of a UR arm in UR's convention: link i is
///   A_i(theta_i) = Rz(theta_i + delta_theta_i) Tz(d_i + delta_d_i) Tx(a_i + delta_a_i) Rx(alpha_i + delta_alpha_i)
/// and A_1 ... A_6 is the pose of the flange (tool0, DH frame 6) in the controller's base frame
/// (DH frame 0). Index 0 is joint 1 (shoulder pan). SI units (m, rad).
///
/// The delta_* entries are a robot's factory calibration (UR's calibration.conf, the same
/// names); all zero for the nominal model. Ignoring them costs about 1-5 mm at the TCP.
struct DhParameters {
  std::string name;
  std::array<double, 6> a{};
  std::array<double, 6> d{};
  std::array<double, 6> alpha{};
  std::array<double, 6> delta_a{};
  std::array<double, 6> delta_d{};
  std::array<double, 6> delta_theta{};
  std::array<double, 6> delta_alpha{};

  /// UR10 (CB3): d1 0.1273, a2 -0.612, a3 -0.5723, d4 0.163941, d5 0.1157, d6 0.0922.
  static DhParameters Ur10();
  /// UR10e: d1 0.1807, a2 -0.6127, a3 -0.57155, d4 0.17415, d5 0.11985, d6 0.11655.
  static DhParameters Ur10e();

  /// True when any delta is non-zero.
  bool has_calibration() const;
  /// A copy with every delta zero.
  DhParameters Nominal() const;
};

}  // namespace tracepick::motion
