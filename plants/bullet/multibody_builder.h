#pragma once

// Internal to the Bullet plant: this header includes Bullet (double precision), unlike the
// plant's public headers.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::bullet {

/// Where a URDF link lives in the btMultiBody: the Bullet link (-1 = base) and the pose of the
/// URDF link frame L in that Bullet link's frame K (Bullet link frames sit at the centre of mass
/// with principal axes; URDF links joined by fixed joints are merged into one Bullet link).
struct LinkFrame {
  int bullet_link = -1;
  Eigen::Isometry3d X_KL{Eigen::Isometry3d::Identity()};
};

/// One movable URDF joint, which is one Bullet link's joint (same index).
struct MultiBodyJoint {
  std::string name;
  motion::JointType type = motion::JointType::kRevolute;
  double lower = 0.0, upper = 0.0;  ///< position limits (+-inf for continuous)
  double velocity_limit = 0.0;      ///< rad/s or m/s (inf when the URDF gives none)
  double effort_limit = 0.0;        ///< N m or N (inf when the URDF gives none)
  std::optional<motion::JointMimic> mimic;
};

/// A btMultiBody built from a RobotModel, with the shapes it references (it owns them; the
/// btMultiBody itself must be removed from any world before this is destroyed).
struct MultiBodyModel {
  std::unique_ptr<btMultiBody> body;
  /// Per Bullet link (index 0 = base, i + 1 = link i): its compound collision shape, or null.
  std::vector<std::unique_ptr<btCompoundShape>> link_shapes;
  std::vector<std::unique_ptr<btCollisionShape>> child_shapes;
  /// A child of a link's compound: its pose in the Bullet link frame K and its shape.
  struct LinkShape {
    btTransform X_KG;
    btCollisionShape* shape;
  };
  /// Per Bullet link: its shapes other than the vacuum cups, in URDF order.
  std::vector<std::vector<LinkShape>> fixed_shapes;
  /// Per pad size (index: plants::PadSize) and Bullet link: the shapes of that interchangeable cup
  /// (the URDF collisions plants::PadOfCollision names). The compounds hold one cup at a time.
  std::array<std::vector<std::vector<LinkShape>>, 3> pad_shapes;
  std::optional<plants::PadSize> mounted_pad;  ///< none: the model has no cups
  /// Puts cup `pad` on the gripper: the compounds that carry cups are rebuilt from the fixed
  /// shapes and that cup's, in a fixed order (so a world that mounted other cups before, or none,
  /// is the same). Returns false when it is mounted already or the model has no cups; after true,
  /// update the link colliders' AABBs.
  bool MountPad(plants::PadSize pad);
  /// MountPad's work, also when `pad` is mounted (BuildMultiBody mounts L so).
  void RebuildCompounds(plants::PadSize pad);
  /// Per Bullet link i: the movable joint that carries it.
  std::vector<MultiBodyJoint> joints;
  std::map<std::string, LinkFrame> frames;  ///< every URDF link by name
  std::string source;                       ///< for messages, e.g. "URDF '/path/ur10.urdf'"

  /// Pose in W of URDF link `name` (std::logic_error naming it when unknown), from the
  /// multibody's current joint positions.
  Eigen::Isometry3d CalcLinkPose(const std::string& name) const;
  Eigen::Isometry3d CalcBulletLinkPose(int bullet_link) const;
  int JointIndex(const std::string& name) const;  ///< std::logic_error naming it when unknown
};

/// Collision margin of convex hulls built from meshes (Bullet's default, 4 cm, is far too big).
inline constexpr double kMeshHullMargin = 0.002;
/// Margin of boxes and cylinders (inside their extents in Bullet) and spheres.
inline constexpr double kPrimitiveMargin = 0.001;

/// Builds a fixed-base btMultiBody from `model`: one Bullet link per movable joint (revolute,
/// continuous, prismatic), links on fixed joints merged into their parent (mass, inertia and
/// shapes combined); collision boxes, cylinders and spheres as Bullet primitives, meshes (STL/OBJ)
/// as convex hulls with a 2 mm margin; with the L vacuum cup mounted when the model has cups.
/// `source` names the model in messages (e.g. "URDF 'x.urdf'").
/// Throws std::runtime_error naming source, link or joint and the problem: a link on a movable
/// joint without mass or with a zero principal inertia, a missing or unreadable mesh file, a
/// package:// mesh URI, a mesh with fewer than 4 distinct vertices.
MultiBodyModel BuildMultiBody(const motion::RobotModel& model, const std::string& source);

/// A cylinder along z (radius, full length) as a convex hull prism of `sides` sides with
/// polyhedral features and margin `margin`, shrunk by the margin so its outer surface has the
/// given size. Bullet's implicit btCylinderShape gave wrong deep contacts in flat face-to-face
/// contact with boxes here (a pad 0.5 mm above a box "penetrated" 5.7 mm); polyhedral hulls use
/// Bullet's clipping contact generation, which is exact for flat faces.
std::unique_ptr<btCollisionShape> MakeCylinderHull(double radius, double length, double margin, int sides = 24);
/// A convex hull of `points` with margin `margin` (outside the points), with polyhedral features
/// (clipping contacts) when `polyhedral`.
std::unique_ptr<btCollisionShape> MakeHull(const std::vector<Eigen::Vector3d>& points, double margin, bool polyhedral = true);

/// Eigen <-> Bullet.
btVector3 ToBt(const Eigen::Vector3d& v);
btMatrix3x3 ToBt(const Eigen::Matrix3d& R);
btTransform ToBt(const Eigen::Isometry3d& X);
Eigen::Vector3d ToEigen(const btVector3& v);
Eigen::Matrix3d ToEigen(const btMatrix3x3& R);
Eigen::Isometry3d ToEigen(const btTransform& X);

}  // namespace tracepick::bullet
