#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Geometry>

namespace tracepick::tracepen {

/// Port names shared by every pen source (simulated operator, replay, live UDP stream).
namespace pen_ports {
inline constexpr const char* kXPT = "X_PT";                    ///< Eigen::Isometry3d
inline constexpr const char* kTouch = "touch";                 ///< PenTouch
inline constexpr const char* kTrackingValid = "tracking_valid";  ///< PenTracking
}  // namespace pen_ports

/// A touch/confirm event: the operator touched a point and pressed the button. A consumer acts
/// on a touch whose sequence is greater than the last one it handled; sequence 0 means "no touch
/// yet" (time and pose are then meaningless).
struct PenTouch {
  std::int64_t sequence{0};
  double time{0.0};                                        ///< s, when the touch happened
  Eigen::Isometry3d X_PT{Eigen::Isometry3d::Identity()};   ///< pen tip T in the tracker frame P

  bool operator==(const PenTouch& o) const {
    return sequence == o.sequence && time == o.time && X_PT.isApprox(o.X_PT, 0.0);
  }
};

/// Whether the pen pose on X_PT is current; `reason` says why not (or "ok").
struct PenTracking {
  bool valid{false};
  std::string reason{"no pose yet"};
};

/// The pen tip frame T: z along the pen axis out of the tip (into the touched surface).
/// The pose of a tip pressing on a surface with outward normal n_R at p_R (any yaw).
Eigen::Isometry3d PenTipPoseOnSurface(const Eigen::Vector3d& p_R, const Eigen::Vector3d& n_R);

}  // namespace tracepick::tracepen
