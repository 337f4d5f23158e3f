#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/common/random_generator.h"
#include "tracepick/common/triangle_mesh.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/plant_ports.h"

namespace tracepick::tracepen {

/// Which part the simulated operator touches.
enum class TargetPolicy {
  kTopmost,  ///< the highest part (highest point) with a face up to touch: what a person reaches first
  kRandom,   ///< uniform over the parts that have a mesh
  /// A random part among those a person can touch: a face up with an uncovered spot edge_margin
  /// from its edge, and no other part lying on it (tried in random order; the last one is
  /// touched regardless). Spreads the trials over every part a bin offers.
  kRandomFree,
  kNamed,    ///< the part with `named_id`, or else the lowest-id part of type `named_type`
};

/// How a person with a tracked pen touches a part (thesis 3.3, 5.3).
struct OperatorConfig {
  TargetPolicy policy{TargetPolicy::kTopmost};
  std::string named_type;   ///< kNamed: catalogue type name
  std::int32_t named_id{0};  ///< kNamed: part id (> 0 takes precedence over named_type)
  /// "Good region": surface whose outward normal is within max_tilt of +z_R (suctionable, flat)
  /// and at least min(edge_margin, central_share x the largest distance any point of it has)
  /// from that region's boundary — a person who knows the 30 mm pad aims well inside a face,
  /// and at the middle of a face too small for that; the operator aims at a random such point
  /// (of `candidates` area-uniform samples). A part whose up-facing region has no point
  /// min_face_margin from its edge (a plate standing on its edge) is passed over when the
  /// policy offers another.
  double max_tilt_rad{0.26};
  double edge_margin_m{0.015};
  double central_share{0.6};
  double min_face_margin_m{0.004};
  int candidates{64};
  /// Human placement error: isotropic Gaussian in the surface's tangent plane, per axis (m).
  double placement_sigma_m{0.003};
  /// Lighthouse error: isotropic Gaussian per axis with sigma = tracker_sigma_m +
  /// tracker_sigma_per_m * |p_P - sweet_spot_P| (exact near the stations' sweet spot, a few mm
  /// to cm further out; thesis 5.3, reference/motion-hardware.md).
  double tracker_sigma_m{0.0005};
  double tracker_sigma_per_m{0.01};
  Eigen::Vector3d sweet_spot_P{Eigen::Vector3d::Zero()};
  /// Occlusion: the lighthouse stations' positions in P (empty = not modelled). The pen's
  /// sensors sit pen_sensor_height_m above the tip along the surface normal; a station whose
  /// line of sight to them crosses a part is occluded. Some occluded: sigma x
  /// occluded_sigma_factor; all occluded: the touch fails ("tracking lost").
  std::vector<Eigen::Vector3d> stations_P;
  double pen_sensor_height_m{0.08};
  double occluded_sigma_factor{4.0};
  /// Truth of the tracker frame in the robot base (what calibration estimates).
  Eigen::Isometry3d X_RP{Eigen::Isometry3d::Identity()};
  /// Reaction (see the request, choose the part) and touch (move the pen, press) times, s.
  double reaction_time_s{1.0};
  double touch_time_s{1.5};

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// One simulated touch, with its truth (for tests and evaluation).
struct TouchSample {
  bool ok{false};
  std::string reason;                 ///< why not ok
  std::int32_t part_id{0};
  Eigen::Vector3d p_R_intended{Eigen::Vector3d::Zero()};  ///< the point the operator aimed at
  Eigen::Vector3d p_R_touched{Eigen::Vector3d::Zero()};   ///< where the tip really is
  Eigen::Vector3d n_R{Eigen::Vector3d::UnitZ()};          ///< surface normal there
  double tracker_sigma_m{0.0};                            ///< the lighthouse sigma used
  int occluded_stations{0};                               ///< of config.stations_P
  Eigen::Isometry3d X_PT{Eigen::Isometry3d::Identity()};  ///< what the tracker reports
};

/// The visual mesh of every catalogue part type, keyed by name (what the operator "knows").
std::map<std::string, TriangleMesh> MeshesFromCatalogue(const parts::PartCatalogue& catalogue);

/// The operator model without ports: chooses a part and a point, adds the errors. Part meshes
/// are given per type name in the part frame (e.g. parts::PartCatalogue's visual meshes).
class OperatorModel {
 public:
  /// Throws std::invalid_argument for a bad config or an empty / invalid mesh (naming the type).
  OperatorModel(OperatorConfig config, std::map<std::string, TriangleMesh> meshes);

  const OperatorConfig& config() const { return config_; }
  bool HasMesh(const std::string& type) const { return types_.count(type) > 0; }

  /// Draws one touch. A data problem (no part with a mesh, the named part absent, no surface
  /// facing up) gives ok = false with a reason, not an exception.
  TouchSample Touch(const plants::PartPoses& parts, RandomGenerator* rng) const;

  /// The lighthouse sigma (m) at a point in P.
  double TrackerSigma(const Eigen::Vector3d& p_P) const;

 private:
  struct TypeMesh {
    TriangleMesh mesh;
    std::vector<std::array<int, 3>> welded;                  // triangle corners after welding
    std::map<std::pair<int, int>, std::vector<int>> edges;  // welded edge -> triangles
  };
  /// The parts to try, in order (topmost: every part with a face up, highest first).
  std::vector<const plants::PartPose*> Choose(const plants::PartPoses& parts, RandomGenerator* rng,
                                              std::string* reason) const;
  /// The point aimed at on `target` (and its placement error); false with a reason when it has
  /// no up-facing point, none uncovered, or (need_good_spot) none edge_margin from the edge.
  bool AimAt(const plants::PartPose& target, const plants::PartPoses& parts, RandomGenerator* rng,
             bool need_good_spot, TouchSample* out) const;
  /// Station occlusion and the tracker's error, added to an aimed touch.
  TouchSample AddErrors(const plants::PartPoses& parts, RandomGenerator* rng, TouchSample out) const;

  OperatorConfig config_;
  std::map<std::string, TypeMesh> types_;
};

}  // namespace tracepick::tracepen
