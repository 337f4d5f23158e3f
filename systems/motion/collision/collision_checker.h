#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/collision/allowed_collision_matrix.h"
#include "tracepick/systems/motion/collision/collision_result.h"
#include "tracepick/systems/motion/collision/distance_result.h"
#include "tracepick/systems/motion/collision/path_check_result.h"
#include "tracepick/systems/motion/collision/robot_link_poses.h"
#include "tracepick/systems/motion/kinematics/robot_link.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion {

/// Collision checking of a robot (its links' URDF collision shapes) against itself and a static
/// environment, with FCL. All poses are in the robot's root frame R (the root link, base_link
/// for the UR10); q is RobotLinkPoses' position vector (movable joints without mimics).
///
/// Bodies, each a set of shapes (Shape: a Geometry at X_BG in the body frame B):
///   - robot links: box, cylinder and sphere become FCL primitives, a mesh (STL or OBJ) a
///     triangle BVH (OBBRSS): its surface only, so a shape wholly inside a closed mesh is not a
///     collision. A mesh that cannot be loaded is an error at construction naming link and file.
///   - environment objects (AddEnvironmentObject, AddBin): static, at X_RO. Parts lying in the
///     bin are environment objects too.
///   - attached objects (AttachObject): carried by a link at X_LO, e.g. a grasped part.
/// Environment objects are never checked against each other.
///
/// Allowed collisions (pairs of bodies never checked) start as the defaults: adjacent links
/// (parent and child through a joint, frames without geometry such as tool0 skipped, so
/// wrist_3_link-gripper_body is adjacent) and links joined by fixed joints only (their relative
/// pose is constant). Add pairs with AllowCollision (e.g. base_link and the table it stands on)
/// and from ComputeDefaultAllowedPairs, MoveIt-SRDF style.
///
/// Queries: per-shape world AABBs (tight for each primitive; FCL's own are cubes around the
/// bounding sphere) prune self pairs and feed an FCL dynamic AABB tree holding the environment
/// (the broadphase); surviving pairs go to FCL's narrowphase (libccd GJK). Shapes that only
/// touch (distance ~0) may be reported either way: keep a margin where it matters. Joint limits
/// are not enforced: geometry is checked wherever q puts it. Errors: std::logic_error for API
/// misuse (q of the wrong size or not finite, unknown or duplicate names, bad sizes or poses)
/// naming the body, shape or value; std::runtime_error for mesh files.
///
/// Queries update the FCL objects' poses in place, so they are non-const and one checker must
/// not be used from several threads at once: give each thread its own copy (copying rebuilds
/// the FCL objects and shares the immutable geometry). After the first query (which builds the
/// broadphase) the checker itself allocates nothing in IsInCollision, the per-sample checks of
/// CheckPath, or CheckConfiguration into a reused CollisionResult that already holds as many
/// pairs (their strings are overwritten in place); FCL 0.7's libccd narrowphase does allocate
/// two small support objects per pair it tests.
class CollisionChecker {
 public:
  /// Builds the robot bodies from `model`'s link collision shapes.
  explicit CollisionChecker(const RobotModel& model);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker& other);
  CollisionChecker& operator=(const CollisionChecker& other);
  CollisionChecker(CollisionChecker&& other) noexcept;
  CollisionChecker& operator=(CollisionChecker&& other) noexcept;

  const RobotLinkPoses& link_poses() const;
  int num_positions() const { return link_poses().num_positions(); }

  // ----------------------------------------------------------------------- environment

  /// Adds a static object of one or several shapes at X_RO. std::logic_error when the name is
  /// empty or already used by a link or object, a shape has a non-positive or non-finite size,
  /// a pose is not finite or not a rigid transform, or `shapes` is empty; std::runtime_error
  /// when a mesh cannot be loaded.
  void AddEnvironmentObject(const std::string& name, const std::vector<Shape>& shapes, const Eigen::Isometry3d& X_RO);
  void AddEnvironmentObject(const std::string& name, const Geometry& geometry, const Eigen::Isometry3d& X_RO);

  /// Adds an open box (a bin) as one environment object of five boxes named "floor",
  /// "wall_+x", "wall_-x", "wall_+y", "wall_-y". Bin frame B: origin at the centre of the inner
  /// floor surface, z up; the inner space is inner_size.x() x inner_size.y() (along B's x, y)
  /// and inner_size.z() deep, so the rim is at z = inner_size.z() in B. Walls and floor are
  /// `wall_thickness` thick (the outside is inner + 2 wall_thickness wide, the floor's underside
  /// at z = -wall_thickness). std::logic_error for a non-positive or non-finite size.
  void AddBin(const std::string& name, const Eigen::Isometry3d& X_RB, const Eigen::Vector3d& inner_size,
              double wall_thickness);

  /// Attaches an object to robot link `link` at X_LO (a grasped part): it moves with the link
  /// and is checked against the environment and the other links. Its collisions with `link`
  /// and every link rigidly joined to it (for tcp: the gripper body, wrist_3_link...) are
  /// allowed; allow others (e.g. the fingers) with AllowCollision. Errors as
  /// AddEnvironmentObject, plus std::logic_error for an unknown link.
  void AttachObject(const std::string& name, const std::string& link, const std::vector<Shape>& shapes,
                    const Eigen::Isometry3d& X_LO);
  void AttachObject(const std::string& name, const std::string& link, const Geometry& geometry,
                    const Eigen::Isometry3d& X_LO);

  /// Moves an object: X_RO for environment objects, X_LO for attached ones.
  void SetObjectPose(const std::string& name, const Eigen::Isometry3d& X);
  /// Removes an environment or attached object and the allowed pairs that name it.
  /// std::logic_error naming it when there is no such object (links cannot be removed).
  void RemoveObject(const std::string& name);
  bool HasObject(const std::string& name) const;
  /// Environment and attached objects, in the order they were added.
  std::vector<std::string> GetObjectNames() const;

  // ---------------------------------------------------------------- allowed collisions

  /// Never check bodies `a` and `b` (links or objects; a link without geometry is accepted
  /// and has no effect). std::logic_error naming the name that is neither a link nor an
  /// object, or for a == b.
  void AllowCollision(const std::string& a, const std::string& b);
  /// Adds every entry (with its reason), checking all names first.
  void AllowCollisions(const std::vector<AllowedCollisionMatrix::Entry>& entries);
  /// Checks {a, b} again; returns whether it had been allowed. Names checked as above.
  bool DisallowCollision(const std::string& a, const std::string& b);
  bool IsCollisionAllowed(const std::string& a, const std::string& b) const;
  const AllowedCollisionMatrix& allowed_collisions() const;
  /// Replaces the whole matrix (defaults included), checking every name first.
  void SetAllowedCollisions(const AllowedCollisionMatrix& matrix);

  /// The sampling pass of MoveIt's setup assistant: checks `samples` random configurations
  /// (uniform within the joint limits, continuous joints in [-pi, pi]; deterministic for a
  /// `seed`) for self collision only, and returns the pairs of moving bodies (links, attached
  /// objects) not yet allowed that collided in >= 95% of them (kAlways: e.g. two housings that
  /// overlap by design) or in none (kNever). It does not change the matrix: pass the result to
  /// AllowCollisions. "Never" is statistical: a pair that collides only in a small corner of
  /// the joint space can be missed, so use enough samples (MoveIt uses 10000) and review the
  /// list; drop the kNever entries for a conservative setup. std::logic_error for samples < 1.
  std::vector<AllowedCollisionMatrix::Entry> ComputeDefaultAllowedPairs(int samples, uint64_t seed);

  // --------------------------------------------------------------------------- queries

  /// Every colliding shape pair at q (self and environment).
  CollisionResult CheckConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// The same into `result`, reusing its storage.
  void CheckConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionResult* result);
  /// Whether anything collides at q; stops at the first pair found (the fastest query).
  bool IsInCollision(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// The smallest distance between any two checked shapes (FCL distance; 0 in collision).
  /// Self pairs count: on the UR10 the wrist-3 housing stays ~10 mm from the gripper body.
  DistanceResult MinimumDistance(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// The same over robot-vs-environment pairs only (clearance to the table, bin, parts).
  DistanceResult MinimumDistanceToEnvironment(const Eigen::Ref<const Eigen::VectorXd>& q);

  /// Checks the straight joint-space segment q_a -> q_b at n + 1 evenly spaced samples (both
  /// endpoints included), n = ceil(CalcMotionBound(q_a, q_b) / max_step), so that no point of
  /// any collision geometry moves more than max_step (m) between two consecutive checks.
  /// Stops at the first colliding sample and reports it with its pairs. An obstacle thicker
  /// than max_step that some geometry passes through is therefore always caught; thinner ones
  /// can be stepped over. std::logic_error for bad q, max_step not positive and finite, or a
  /// motion needing more than 1e7 checks.
  PathCheckResult CheckPath(const Eigen::Ref<const Eigen::VectorXd>& q_a, const Eigen::Ref<const Eigen::VectorXd>& q_b,
                            double max_step);
  /// The same for the piecewise-linear motion through the columns of `positions`
  /// (num_positions() x N, as JointTrajectory::Samples::position), N >= 1.
  PathCheckResult CheckTrajectory(const Eigen::Ref<const Eigen::MatrixXd>& positions, double max_step);

  /// A conservative bound (m) on how far any point of any collision geometry (attached objects
  /// included) moves along the joint-space segment q_a -> q_b: sum over position variables of
  /// |dq_i| * w_i, where w_i sums, over the joints q_i drives (mimics with |multiplier|), the
  /// largest possible distance of any geometry below the joint from the joint axis (revolute:
  /// joint-to-joint offsets along the tree plus each shape's reach from its link frame,
  /// prismatic travel at its largest, independent of the configuration) or 1 (prismatic).
  double CalcMotionBound(const Eigen::Ref<const Eigen::VectorXd>& q_a, const Eigen::Ref<const Eigen::VectorXd>& q_b);
  /// The weights w_i above (m/rad for revolute, m/m for prismatic variables), for prismatic
  /// joints within their limits.
  Eigen::VectorXd CalcMotionWeights();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tracepick::motion
