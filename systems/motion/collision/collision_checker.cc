#include "tracepick/systems/motion/collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "tracepick/common/mesh_io.h"
#include "tracepick/common/triangle_mesh.h"


namespace tracepick::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A URDF/object mesh in metres: the file's numbers times `scale` (URDF <mesh scale>; STL files
// exported in millimetres need 0.001). Errors name the body/shape (`where`) and the file.
TriangleMesh ReadScaledMesh(const std::string& where, const std::string& path, const Eigen::Vector3d& scale) {
  const std::string prefix = "CollisionChecker: " + where + ": ";
  if (path.rfind("package://", 0) == 0) {
    throw std::runtime_error(prefix + "mesh file '" + path +
                             "': package:// URIs are not resolved (no ROS here): give a file path");
  }
  if (!(scale.array() > 0.0).all() || !scale.allFinite()) {
    throw std::runtime_error(prefix + "mesh file '" + path + "': scale must be positive and finite");
  }
  try {
    TriangleMesh mesh = ReadMesh(path).Transformed(Eigen::Isometry3d::Identity(), scale);
    mesh.Validate(path);
    return mesh;
  } catch (const std::exception& e) {
    throw std::runtime_error(prefix + e.what());  // mesh_io's messages start with the file name
  }
}
// Pairs colliding in at least this fraction of the samples are "always in collision".
constexpr double kAlwaysFraction = 0.95;
constexpr long kMaxPathChecks = 10'000'000;
// libccd's GJK/MPR: about 4x faster than FCL's own (GST_INDEP) on the UR10's cylinder and box
// pairs, with the same answers on 20000 random configurations (up to touching contacts).
constexpr fcl::GJKSolverType kSolver = fcl::GST_LIBCCD;

std::string Fmt(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string Fmt(const Eigen::Vector3d& v) { return Fmt(v.x()) + " " + Fmt(v.y()) + " " + Fmt(v.z()); }

// A collision object whose world AABB we set ourselves: FCL's own computeAABB() bounds a
// rotated shape by a cube around its bounding sphere, far too loose for the long arm tubes.
class FclObject final : public fcl::CollisionObjectd {
 public:
  explicit FclObject(const std::shared_ptr<fcl::CollisionGeometryd>& geometry) : fcl::CollisionObjectd(geometry) {}
  void SetAabb(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    aabb.min_ = lo;
    aabb.max_ = hi;
  }
};

void CheckPose(const std::string& where, const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) throw std::logic_error(where + ": pose is not finite");
  const Eigen::Matrix3d R = X.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0.0) {
    throw std::logic_error(where + ": pose rotation is not a rotation matrix");
  }
}

void CheckGeometry(const std::string& where, const Geometry& g) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  switch (g.type) {
    case GeometryType::kBox:
      if (!(positive(g.box_size.x()) && positive(g.box_size.y()) && positive(g.box_size.z()))) {
        throw std::logic_error(where + ": box size must be positive and finite, got " + Fmt(g.box_size));
      }
      return;
    case GeometryType::kCylinder:
      if (!positive(g.radius) || !positive(g.length)) {
        throw std::logic_error(where + ": cylinder radius and length must be positive and finite, got radius " +
                               Fmt(g.radius) + ", length " + Fmt(g.length));
      }
      return;
    case GeometryType::kSphere:
      if (!positive(g.radius)) throw std::logic_error(where + ": sphere radius must be positive and finite, got " + Fmt(g.radius));
      return;
    case GeometryType::kMesh:
      if (g.mesh_path.empty() && g.mesh_filename.empty()) throw std::logic_error(where + ": mesh has no file name");
      if (!(positive(g.mesh_scale.x()) && positive(g.mesh_scale.y()) && positive(g.mesh_scale.z()))) {
        throw std::logic_error(where + ": mesh scale must be positive and finite, got " + Fmt(g.mesh_scale));
      }
      return;
  }
}

// The pair order of one unordered body pair in a dense matrix.
inline int PairIndex(int a, int b, int n) { return a * n + b; }

}  // namespace

class CollisionChecker::Impl {
 public:
  // The description a checker is built from; everything else is derived (and rebuilt when the
  // description changes).
  struct Body {
    std::string name;
    CollisionBodyKind kind;
    int link;                                          // robot or attached: the carrying link; -1 otherwise
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // attached: X_LO; environment: X_RO
    std::vector<Shape> shapes;
  };

  // One FCL shape. X_BG is in the carrying link's frame for moving bodies (attached: X_LO X_OG),
  // in R for the environment.
  struct ShapeRecord {
    int body = -1;
    int index = 0;  // in the body's shape list
    std::string name;
    Geometry geometry;
    Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
    std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry;
    std::unique_ptr<FclObject> object;
    Eigen::Vector3d local_center = Eigen::Vector3d::Zero();  // mesh: its AABB in G
    Eigen::Vector3d local_half = Eigen::Vector3d::Zero();
    double reach = 0.0;  // largest distance of a point of the shape from the body frame origin
    Eigen::Vector3d lo, hi;  // world AABB
  };

  explicit Impl(const RobotModel& model) : model_(model), poses_(model) {
    for (const RobotLink& link : model.links()) {
      Body body{link.name, CollisionBodyKind::kRobotLink, poses_.GetLinkIndex(link.name), Eigen::Isometry3d::Identity(),
                link.collisions};
      AddBodyShapes(&body, "link '" + link.name + "'", &shapes_);
      bodies_.push_back(std::move(body));
    }
    num_links_ = static_cast<int>(bodies_.size());
    BuildTreeData();
    AddDefaultAllowedPairs();
    request_.num_max_contacts = 1;
    request_.enable_contact = false;
    request_.gjk_solver_type = kSolver;
    distance_request_.enable_nearest_points = true;
    distance_request_.gjk_solver_type = kSolver;
  }

  Impl(const Impl& other)
      : model_(other.model_),
        poses_(other.poses_),
        bodies_(other.bodies_),
        num_links_(other.num_links_),
        acm_(other.acm_),
        tree_(other.tree_),
        request_(other.request_),
        distance_request_(other.distance_request_) {
    // New FCL objects (their transforms are per checker), same immutable geometry.
    for (const auto& shape : other.shapes_) {
      auto copy = std::make_unique<ShapeRecord>();
      copy->body = shape->body;
      copy->index = shape->index;
      copy->name = shape->name;
      copy->geometry = shape->geometry;
      copy->X_BG = shape->X_BG;
      copy->fcl_geometry = shape->fcl_geometry;
      copy->object = std::make_unique<FclObject>(copy->fcl_geometry);
      copy->local_center = shape->local_center;
      copy->local_half = shape->local_half;
      copy->reach = shape->reach;
      shapes_.push_back(std::move(copy));
    }
  }

  const RobotLinkPoses& poses() const { return poses_; }

  // ------------------------------------------------------------------------ description

  int FindBody(const std::string& name) const {
    for (size_t i = 0; i < bodies_.size(); ++i) {
      if (bodies_[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }

  int FindObject(const std::string& name) const {
    const int i = FindBody(name);
    if (i < num_links_) {
      throw std::logic_error("CollisionChecker: no environment or attached object '" + name + "'" +
                             (i >= 0 ? " ('" + name + "' is a robot link)" : ""));
    }
    return i;
  }

  void CheckBodyName(const std::string& name) const {
    if (FindBody(name) < 0) {
      throw std::logic_error("CollisionChecker: '" + name + "' is neither a link of robot model '" + model_.name() +
                             "' nor an environment or attached object");
    }
  }

  void AddObject(Body body) {
    const std::string what = body.kind == CollisionBodyKind::kEnvironment ? "environment object" : "attached object";
    if (body.name.empty()) throw std::logic_error("CollisionChecker: an " + what + " needs a name");
    const int existing = FindBody(body.name);
    if (existing >= 0) {
      throw std::logic_error("CollisionChecker: " + what + " '" + body.name + "': the name is already used by " +
                             (existing < num_links_ ? "a robot link" : "another object"));
    }
    const std::string where = what + " '" + body.name + "'";
    if (body.shapes.empty()) throw std::logic_error("CollisionChecker: " + where + " has no shapes");
    CheckPose("CollisionChecker: " + where, body.X);
    // Built into a scratch list first, so a bad shape leaves the checker unchanged.
    std::vector<std::unique_ptr<ShapeRecord>> records;
    body.link = body.kind == CollisionBodyKind::kAttached ? body.link : -1;
    AddBodyShapes(&body, where, &records);
    const int index = static_cast<int>(bodies_.size());
    for (auto& record : records) {
      record->body = index;
      shapes_.push_back(std::move(record));
    }
    if (body.kind == CollisionBodyKind::kAttached) {
      for (int link = 0; link < num_links_; ++link) {
        const bool carrier = link == body.link || !bodies_[link].shapes.empty();
        if (carrier && tree_.rigid_group[link] == tree_.rigid_group[body.link]) {
          acm_.Allow(body.name, bodies_[link].name, AllowedCollisionReason::kAttached);
        }
      }
    }
    bodies_.push_back(std::move(body));
    dirty_ = true;
  }

  void RemoveObject(const std::string& name) {
    const int index = FindObject(name);
    bodies_.erase(bodies_.begin() + index);
    shapes_.erase(std::remove_if(shapes_.begin(), shapes_.end(), [&](const auto& s) { return s->body == index; }),
                  shapes_.end());
    for (auto& s : shapes_) {
      if (s->body > index) --s->body;
    }
    acm_.RemoveAll(name);
    dirty_ = true;
  }

  void SetObjectPose(const std::string& name, const Eigen::Isometry3d& X) {
    const int index = FindObject(name);
    Body& body = bodies_[index];
    CheckPose("CollisionChecker: object '" + name + "'", X);
    for (auto& s : shapes_) {
      if (s->body == index) s->X_BG = X * body.shapes[s->index].X_LG;
    }
    body.X = X;
    dirty_ = true;
  }

  std::vector<std::string> ObjectNames() const {
    std::vector<std::string> names;
    for (size_t i = num_links_; i < bodies_.size(); ++i) names.push_back(bodies_[i].name);
    return names;
  }

  AllowedCollisionMatrix& acm() { return acm_; }
  const AllowedCollisionMatrix& acm() const { return acm_; }
  void MarkDirty() { dirty_ = true; }

  // ---------------------------------------------------------------------------- queries

  // Poses every moving shape at q (FK, FCL transform, tight AABB).
  void Update(const Eigen::Ref<const Eigen::VectorXd>& q) {
    EnsureReady();
    poses_.CalcPoses(q, &X_RL_);
    for (ShapeRecord* s : moving_) {
      const Eigen::Isometry3d X_RG = X_RL_[bodies_[s->body].link] * s->X_BG;
      s->object->setTransform(X_RG);
      UpdateAabb(s, X_RG);
    }
  }

  // Checks self pairs, then the environment; records into `result` unless null (overwriting
  // its pairs in place, so their strings keep their storage, then trimming it); with
  // `stop_at_first` returns at the first pair.
  bool Check(CollisionResult* result, bool stop_at_first) {
    recorded_ = 0;
    if (result) result->in_collision = false;
    const bool hit = CheckPairs(result, stop_at_first);
    if (result) result->pairs.resize(recorded_);
    return hit;
  }

  bool CheckPairs(CollisionResult* result, bool stop_at_first) {
    bool found = false;
    for (const auto& [i, j] : self_pairs_) {
      const ShapeRecord& a = *moving_[i];
      const ShapeRecord& b = *moving_[j];
      if (!Overlap(a, b) || !Narrowphase(a, b)) continue;
      found = true;
      if (result) Record(a, b, result);
      if (stop_at_first) return true;
    }
    if (env_manager_.size() == 0) return found;
    EnvQuery query{this, result, stop_at_first, nullptr, false};
    for (ShapeRecord* s : moving_) {
      query.moving = s;
      env_manager_.collide(s->object.get(), &query, &EnvCallback);
      if (query.found && stop_at_first) return true;
    }
    return found || query.found;
  }

  // Self pairs found in collision at the current poses, for the sampling pass: body pairs.
  void CollidingSelfBodyPairs(std::vector<char>* hit) {
    std::fill(hit->begin(), hit->end(), 0);
    const int n = static_cast<int>(bodies_.size());
    for (const auto& [i, j] : self_pairs_) {
      const ShapeRecord& a = *moving_[i];
      const ShapeRecord& b = *moving_[j];
      const int index = PairIndex(a.body, b.body, n);
      if ((*hit)[index] || !Overlap(a, b) || !Narrowphase(a, b)) continue;
      (*hit)[index] = 1;
    }
  }

  DistanceResult MinimumDistance(bool self) {
    DistanceResult out;
    for (const auto& [i, j] : self ? self_pairs_ : no_pairs_) {
      const ShapeRecord& a = *moving_[i];
      const ShapeRecord& b = *moving_[j];
      if (AabbDistance(a, b) >= out.distance) continue;
      ShapeDistance(a, b, &out);
      if (out.distance <= 0.0) return out;
    }
    if (env_manager_.size() == 0) return out;
    EnvDistanceQuery query{this, nullptr, &out};
    for (ShapeRecord* s : moving_) {
      query.moving = s;
      env_manager_.distance(s->object.get(), &query, &EnvDistanceCallback);
      if (out.distance <= 0.0) return out;
    }
    return out;
  }

  // w_i of CollisionChecker::CalcMotionBound. Prismatic travel: the limits, widened to the
  // values at q_a and q_b when given (the segment stays between them).
  void MotionWeights(const Eigen::VectorXd* q_a, const Eigen::VectorXd* q_b, Eigen::VectorXd* weights) {
    EnsureReady();
    const TreeData& t = tree_;
    // reach[L]: farthest geometry point below (and on) L from L's origin, bottom-up.
    std::vector<double>& reach = reach_scratch_;
    reach.assign(num_links_, 0.0);
    for (int link = 0; link < num_links_; ++link) reach[link] = link_reach_[link];
    for (auto it = t.joints.rbegin(); it != t.joints.rend(); ++it) {
      double travel = it->travel;
      if (it->prismatic && q_a && q_b) {
        const double va = it->multiplier * (*q_a)[it->position] + it->offset;
        const double vb = it->multiplier * (*q_b)[it->position] + it->offset;
        travel = std::max({travel, std::abs(va), std::abs(vb)});
      }
      reach[it->parent] = std::max(reach[it->parent], it->offset_norm + travel + reach[it->child]);
    }
    weights->setZero(poses_.num_positions());
    for (const TreeJoint& joint : t.joints) {
      if (joint.position < 0) continue;
      (*weights)[joint.position] += std::abs(joint.multiplier) * (joint.prismatic ? 1.0 : reach[joint.child]);
    }
  }

  void EnsureReady() {
    if (!dirty_) return;
    Rebuild();
    dirty_ = false;
  }

 private:
  // Per joint of the tree, parents before children, for the motion bound.
  struct TreeJoint {
    int parent;
    int child;
    double offset_norm;  // |p_PJ|
    bool prismatic;
    int position;        // driving q entry, -1 for fixed joints
    double multiplier;
    double offset;
    double travel;       // prismatic: largest |value| within the limits
  };
  struct TreeData {
    std::vector<TreeJoint> joints;
    std::vector<int> parent_body;  // nearest ancestor link with geometry (through frames without), -1
    std::vector<int> rigid_group;  // links joined by fixed joints share a group
  };

  struct EnvQuery {
    Impl* self;
    CollisionResult* result;
    bool stop_at_first;
    ShapeRecord* moving;
    bool found;
  };
  struct EnvDistanceQuery {
    Impl* self;
    ShapeRecord* moving;
    DistanceResult* out;
  };

  static bool EnvCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* query = static_cast<EnvQuery*>(data);
    Impl* self = query->self;
    const ShapeRecord* env = static_cast<const ShapeRecord*>(o1 == query->moving->object.get() ? o2->getUserData()
                                                                                                : o1->getUserData());
    const ShapeRecord& moving = *query->moving;
    if (self->allowed_[PairIndex(moving.body, env->body, static_cast<int>(self->bodies_.size()))]) return false;
    if (!self->Narrowphase(moving, *env)) return false;
    query->found = true;
    if (query->result) self->Record(moving, *env, query->result);
    return query->stop_at_first;
  }

  static bool EnvDistanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data, double& dist) {
    auto* query = static_cast<EnvDistanceQuery*>(data);
    Impl* self = query->self;
    const ShapeRecord* env = static_cast<const ShapeRecord*>(o1 == query->moving->object.get() ? o2->getUserData()
                                                                                                : o1->getUserData());
    const ShapeRecord& moving = *query->moving;
    // The tree prunes inner nodes by AABB distance, but hands over every leaf it reaches.
    if (!self->allowed_[PairIndex(moving.body, env->body, static_cast<int>(self->bodies_.size()))] &&
        AabbDistance(moving, *env) < query->out->distance) {
      self->ShapeDistance(moving, *env, query->out);
    }
    dist = query->out->distance;  // prunes the tree below the best so far
    return query->out->distance <= 0.0;
  }

  static bool Overlap(const ShapeRecord& a, const ShapeRecord& b) {
    return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
  }

  static double AabbDistance(const ShapeRecord& a, const ShapeRecord& b) {
    const Eigen::Vector3d gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
    return gap.norm();
  }

  bool Narrowphase(const ShapeRecord& a, const ShapeRecord& b) {
    fcl_result_.clear();
    fcl::collide(a.object.get(), b.object.get(), request_, fcl_result_);
    return fcl_result_.isCollision();
  }

  void ShapeDistance(const ShapeRecord& a, const ShapeRecord& b, DistanceResult* out) {
    fcl_distance_.clear();
    double d = fcl::distance(a.object.get(), b.object.get(), distance_request_, fcl_distance_);
    // FCL reports a negative (implementation-defined) value for penetration: 0 here. A NaN
    // from a degenerate GJK case falls back to the collision test.
    if (!(d > 0.0)) d = Narrowphase(a, b) ? 0.0 : std::max(0.0, std::isnan(d) ? AabbDistance(a, b) : d);
    if (d >= out->distance) return;
    out->distance = d;
    out->has_pair = true;
    FillPair(a, b, &out->pair);
    out->p_R_a = fcl_distance_.nearest_points[0];
    out->p_R_b = fcl_distance_.nearest_points[1];
    if (!out->p_R_a.allFinite() || !out->p_R_b.allFinite() || d == 0.0) {
      out->p_R_a = a.object->getTranslation();
      out->p_R_b = b.object->getTranslation();
    }
  }

  void FillPair(const ShapeRecord& a, const ShapeRecord& b, CollisionPair* pair) const {
    const Body& ba = bodies_[a.body];
    const Body& bb = bodies_[b.body];
    pair->body_a = ba.name;
    pair->shape_a = a.name;
    pair->kind_a = ba.kind;
    pair->body_b = bb.name;
    pair->shape_b = b.name;
    pair->kind_b = bb.kind;
  }

  void Record(const ShapeRecord& a, const ShapeRecord& b, CollisionResult* result) {
    result->in_collision = true;
    if (recorded_ == result->pairs.size()) result->pairs.emplace_back();
    FillPair(a, b, &result->pairs[recorded_++]);
  }

  static void UpdateAabb(ShapeRecord* s, const Eigen::Isometry3d& X_RG) {
    const Eigen::Matrix3d& R = X_RG.linear();
    Eigen::Vector3d center = X_RG.translation();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (s->geometry.type) {
      case GeometryType::kBox: half = R.cwiseAbs() * (0.5 * s->geometry.box_size); break;
      case GeometryType::kSphere: half.setConstant(s->geometry.radius); break;
      case GeometryType::kCylinder: {
        // Exact: the disc radius across the axis plus half the length along it, per world axis.
        const Eigen::Vector3d a = R.col(2);
        const double r = s->geometry.radius, h = 0.5 * s->geometry.length;
        for (int k = 0; k < 3; ++k) half[k] = r * std::sqrt(std::max(0.0, 1.0 - a[k] * a[k])) + h * std::abs(a[k]);
        break;
      }
      case GeometryType::kMesh:
        center = X_RG * s->local_center;
        half = R.cwiseAbs() * s->local_half;
        break;
    }
    s->lo = center - half;
    s->hi = center + half;
    s->object->SetAabb(s->lo, s->hi);
  }

  std::shared_ptr<fcl::CollisionGeometryd> MakeGeometry(const std::string& where, const Geometry& g, ShapeRecord* s) {
    switch (g.type) {
      case GeometryType::kBox:
        s->reach = 0.5 * g.box_size.norm();
        return std::make_shared<fcl::Boxd>(g.box_size.x(), g.box_size.y(), g.box_size.z());
      case GeometryType::kCylinder:
        s->reach = std::hypot(g.radius, 0.5 * g.length);
        return std::make_shared<fcl::Cylinderd>(g.radius, g.length);
      case GeometryType::kSphere:
        s->reach = g.radius;
        return std::make_shared<fcl::Sphered>(g.radius);
      case GeometryType::kMesh: {
        const std::string path = g.mesh_path.empty() ? g.mesh_filename : g.mesh_path;
        const TriangleMesh mesh = ReadScaledMesh(where, path, g.mesh_scale);
        std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(mesh.triangles.size());
        for (const Eigen::Vector3i& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
        model->addSubModel(vertices, triangles);
        model->endModel();
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = Eigen::Vector3d::Constant(-kInf);
        double reach = 0.0;
        for (const Eigen::Vector3d& v : mesh.vertices) {
          lo = lo.cwiseMin(v);
          hi = hi.cwiseMax(v);
          reach = std::max(reach, v.norm());
        }
        s->local_center = 0.5 * (lo + hi);
        s->local_half = 0.5 * (hi - lo);
        s->reach = reach;
        return model;
      }
    }
    throw std::logic_error("CollisionChecker: " + where + ": unknown geometry type");
  }

  // Shapes of `body` into `out` (body index set by the caller for objects).
  void AddBodyShapes(Body* body, const std::string& where, std::vector<std::unique_ptr<ShapeRecord>>* out) {
    for (size_t i = 0; i < body->shapes.size(); ++i) {
      const Shape& shape = body->shapes[i];
      auto s = std::make_unique<ShapeRecord>();
      s->body = static_cast<int>(bodies_.size());
      s->index = static_cast<int>(i);
      s->name = shape.name.empty() ? "#" + std::to_string(i) : shape.name;
      const std::string shape_where = where + ": shape '" + s->name + "'";
      CheckPose("CollisionChecker: " + shape_where, shape.X_LG);
      CheckGeometry("CollisionChecker: " + shape_where, shape.geometry);
      s->geometry = shape.geometry;
      // Robot links and attached objects live in the link frame; environment shapes in R.
      s->X_BG = body->X * shape.X_LG;
      s->fcl_geometry = MakeGeometry(shape_where, shape.geometry, s.get());
      s->object = std::make_unique<FclObject>(s->fcl_geometry);
      out->push_back(std::move(s));
    }
  }

  void BuildTreeData() {
    TreeData& t = tree_;
    const int n = num_links_;
    std::vector<int> parent_link(n, -1);
    std::vector<bool> fixed_to_parent(n, false);
    std::unordered_map<std::string, int> position_of;
    for (int i = 0; i < poses_.num_positions(); ++i) position_of.emplace(poses_.position_names()[i], i);
    // Parents before children: walk down from the root by repeatedly placing joints whose
    // parent is placed (the model is a tree, checked by RobotModel).
    std::vector<bool> placed(n, false);
    placed[poses_.GetLinkIndex(model_.root_link().name)] = true;
    std::vector<bool> used(model_.joints().size(), false);
    for (bool progress = true; progress;) {
      progress = false;
      for (size_t j = 0; j < model_.joints().size(); ++j) {
        const RobotJoint& joint = model_.joints()[j];
        const int p = poses_.GetLinkIndex(joint.parent_link), c = poses_.GetLinkIndex(joint.child_link);
        if (used[j] || !placed[p]) continue;
        used[j] = placed[c] = progress = true;
        parent_link[c] = p;
        fixed_to_parent[c] = !joint.is_movable();
        TreeJoint tj{p, c, joint.X_PJ.translation().norm(), joint.type == JointType::kPrismatic, -1, 0.0, 0.0, 0.0};
        if (joint.is_movable()) {
          const std::string& driver = joint.mimic ? joint.mimic->joint : joint.name;
          tj.position = position_of.at(driver);
          tj.multiplier = joint.mimic ? joint.mimic->multiplier : 1.0;
          tj.offset = joint.mimic ? joint.mimic->offset : 0.0;
          if (tj.prismatic) {
            const RobotJoint& master = model_.GetJoint(driver);
            tj.travel = std::max({std::abs(joint.lower), std::abs(joint.upper),
                                  std::abs(tj.multiplier * master.lower + tj.offset),
                                  std::abs(tj.multiplier * master.upper + tj.offset)});
          }
        }
        t.joints.push_back(tj);
      }
    }
    t.rigid_group.assign(n, -1);
    t.parent_body.assign(n, -1);
    // Groups and geometric parents top-down (joints are in top-down order).
    const int root = poses_.GetLinkIndex(model_.root_link().name);
    t.rigid_group[root] = root;
    for (const TreeJoint& joint : t.joints) {
      t.rigid_group[joint.child] = fixed_to_parent[joint.child] ? t.rigid_group[joint.parent] : joint.child;
      // Skip ancestors without geometry.
      int up = joint.parent;
      while (up >= 0 && bodies_[up].shapes.empty()) up = parent_link[up];
      t.parent_body[joint.child] = up;
    }
  }

  void AddDefaultAllowedPairs() {
    for (int link = 0; link < num_links_; ++link) {
      if (bodies_[link].shapes.empty()) continue;
      const int parent = tree_.parent_body[link];
      if (parent >= 0) acm_.Allow(bodies_[link].name, bodies_[parent].name, AllowedCollisionReason::kAdjacent);
    }
    for (int a = 0; a < num_links_; ++a) {
      for (int b = a + 1; b < num_links_; ++b) {
        if (bodies_[a].shapes.empty() || bodies_[b].shapes.empty()) continue;
        if (tree_.rigid_group[a] == tree_.rigid_group[b] && !acm_.IsAllowed(bodies_[a].name, bodies_[b].name)) {
          acm_.Allow(bodies_[a].name, bodies_[b].name, AllowedCollisionReason::kRigid);
        }
      }
    }
  }

  void Rebuild() {
    const int n = static_cast<int>(bodies_.size());
    allowed_.assign(static_cast<size_t>(n) * n, 0);
    std::unordered_map<std::string, int> index;
    for (int i = 0; i < n; ++i) index.emplace(bodies_[i].name, i);
    for (const AllowedCollisionMatrix::Entry& e : acm_.entries()) {
      const auto a = index.find(e.a), b = index.find(e.b);
      if (a == index.end() || b == index.end()) continue;  // names were checked on entry
      allowed_[PairIndex(a->second, b->second, n)] = allowed_[PairIndex(b->second, a->second, n)] = 1;
    }

    moving_.clear();
    env_.clear();
    for (auto& s : shapes_) {
      s->object->setUserData(s.get());
      (bodies_[s->body].kind == CollisionBodyKind::kEnvironment ? env_ : moving_).push_back(s.get());
    }
    // Moving shapes ordered by body, so pairs come out in link order.
    std::stable_sort(moving_.begin(), moving_.end(), [](const ShapeRecord* a, const ShapeRecord* b) { return a->body < b->body; });
    self_pairs_.clear();
    for (size_t i = 0; i < moving_.size(); ++i) {
      for (size_t j = i + 1; j < moving_.size(); ++j) {
        const int a = moving_[i]->body, b = moving_[j]->body;
        if (a != b && !allowed_[PairIndex(a, b, n)]) self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }

    env_manager_.clear();
    std::vector<fcl::CollisionObjectd*> objects;
    for (ShapeRecord* s : env_) {
      s->object->setTransform(s->X_BG);
      UpdateAabb(s, s->X_BG);
      objects.push_back(s->object.get());
    }
    if (!objects.empty()) {
      env_manager_.registerObjects(objects);
      env_manager_.setup();
    }

    // Reach of each link's own geometry (attached objects included) from its origin.
    link_reach_.assign(num_links_, 0.0);
    for (ShapeRecord* s : moving_) {
      const int link = bodies_[s->body].link;
      link_reach_[link] = std::max(link_reach_[link], s->X_BG.translation().norm() + s->reach);
    }
    X_RL_.resize(num_links_);
  }

  RobotModel model_;
  RobotLinkPoses poses_;
  std::vector<Body> bodies_;  // the model's links (link order), then objects
  int num_links_ = 0;
  AllowedCollisionMatrix acm_;
  TreeData tree_;
  std::vector<std::unique_ptr<ShapeRecord>> shapes_;

  // Derived by Rebuild().
  bool dirty_ = true;
  std::vector<char> allowed_;  // dense body x body
  std::vector<ShapeRecord*> moving_;
  std::vector<ShapeRecord*> env_;
  std::vector<std::pair<int, int>> self_pairs_;  // into moving_
  const std::vector<std::pair<int, int>> no_pairs_;
  fcl::DynamicAABBTreeCollisionManagerd env_manager_;
  std::vector<double> link_reach_;

  // Scratch.
  size_t recorded_ = 0;  // pairs written into the current result
  std::vector<Eigen::Isometry3d> X_RL_;
  std::vector<double> reach_scratch_;
  fcl::CollisionRequestd request_;
  fcl::CollisionResultd fcl_result_;
  fcl::DistanceRequestd distance_request_;
  fcl::DistanceResultd fcl_distance_;

  friend class CollisionChecker;
};

// ============================================================================== CollisionChecker

CollisionChecker::CollisionChecker(const RobotModel& model) : impl_(std::make_unique<Impl>(model)) {}
CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(const CollisionChecker& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
CollisionChecker& CollisionChecker::operator=(const CollisionChecker& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
CollisionChecker::CollisionChecker(CollisionChecker&& other) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&& other) noexcept = default;

const RobotLinkPoses& CollisionChecker::link_poses() const { return impl_->poses(); }

void CollisionChecker::AddEnvironmentObject(const std::string& name, const std::vector<Shape>& shapes,
                                            const Eigen::Isometry3d& X_RO) {
  impl_->AddObject(Impl::Body{name, CollisionBodyKind::kEnvironment, -1, X_RO, shapes});
}

void CollisionChecker::AddEnvironmentObject(const std::string& name, const Geometry& geometry,
                                            const Eigen::Isometry3d& X_RO) {
  AddEnvironmentObject(name, std::vector<Shape>{Shape{"", Eigen::Isometry3d::Identity(), geometry}}, X_RO);
}

void CollisionChecker::AddBin(const std::string& name, const Eigen::Isometry3d& X_RB, const Eigen::Vector3d& inner_size,
                              double wall_thickness) {
  const bool ok = inner_size.allFinite() && (inner_size.array() > 0.0).all() && std::isfinite(wall_thickness) &&
                  wall_thickness > 0.0;
  if (!ok) {
    throw std::logic_error("CollisionChecker: bin '" + name + "': inner size and wall thickness must be positive and finite, got inner size " +
                           Fmt(inner_size) + ", wall thickness " + Fmt(wall_thickness));
  }
  const double x = inner_size.x(), y = inner_size.y(), z = inner_size.z(), t = wall_thickness;
  auto box = [](const std::string& shape, const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
    Shape s{shape, Eigen::Isometry3d::Identity(), Geometry::Box(size.x(), size.y(), size.z())};
    s.X_LG.translation() = center;
    return s;
  };
  // The x walls run the full outer length; the y walls fit between them.
  const std::vector<Shape> shapes{
      box("floor", {x + 2 * t, y + 2 * t, t}, {0, 0, -0.5 * t}),
      box("wall_+x", {t, y + 2 * t, z}, {0.5 * (x + t), 0, 0.5 * z}),
      box("wall_-x", {t, y + 2 * t, z}, {-0.5 * (x + t), 0, 0.5 * z}),
      box("wall_+y", {x, t, z}, {0, 0.5 * (y + t), 0.5 * z}),
      box("wall_-y", {x, t, z}, {0, -0.5 * (y + t), 0.5 * z}),
  };
  AddEnvironmentObject(name, shapes, X_RB);
}

void CollisionChecker::AttachObject(const std::string& name, const std::string& link, const std::vector<Shape>& shapes,
                                    const Eigen::Isometry3d& X_LO) {
  const int body = impl_->FindBody(link);
  if (body < 0 || body >= impl_->num_links_) {
    throw std::logic_error("CollisionChecker: attached object '" + name + "': robot model '" + impl_->model_.name() +
                           "' has no link '" + link + "'");
  }
  impl_->AddObject(Impl::Body{name, CollisionBodyKind::kAttached, body, X_LO, shapes});
}

void CollisionChecker::AttachObject(const std::string& name, const std::string& link, const Geometry& geometry,
                                    const Eigen::Isometry3d& X_LO) {
  AttachObject(name, link, std::vector<Shape>{Shape{"", Eigen::Isometry3d::Identity(), geometry}}, X_LO);
}

void CollisionChecker::SetObjectPose(const std::string& name, const Eigen::Isometry3d& X) { impl_->SetObjectPose(name, X); }
void CollisionChecker::RemoveObject(const std::string& name) { impl_->RemoveObject(name); }
bool CollisionChecker::HasObject(const std::string& name) const { return impl_->FindBody(name) >= impl_->num_links_; }
std::vector<std::string> CollisionChecker::GetObjectNames() const { return impl_->ObjectNames(); }

void CollisionChecker::AllowCollision(const std::string& a, const std::string& b) {
  AllowCollisions({AllowedCollisionMatrix::Entry{a, b, AllowedCollisionReason::kUser}});
}

void CollisionChecker::AllowCollisions(const std::vector<AllowedCollisionMatrix::Entry>& entries) {
  AllowedCollisionMatrix acm = impl_->acm();
  for (const auto& e : entries) {
    impl_->CheckBodyName(e.a);
    impl_->CheckBodyName(e.b);
    acm.Allow(e.a, e.b, e.reason);
  }
  impl_->acm() = std::move(acm);
  impl_->MarkDirty();
}

bool CollisionChecker::DisallowCollision(const std::string& a, const std::string& b) {
  impl_->CheckBodyName(a);
  impl_->CheckBodyName(b);
  impl_->MarkDirty();
  return impl_->acm().Disallow(a, b);
}

bool CollisionChecker::IsCollisionAllowed(const std::string& a, const std::string& b) const {
  impl_->CheckBodyName(a);
  impl_->CheckBodyName(b);
  return impl_->acm().IsAllowed(a, b);
}

const AllowedCollisionMatrix& CollisionChecker::allowed_collisions() const { return impl_->acm(); }

void CollisionChecker::SetAllowedCollisions(const AllowedCollisionMatrix& matrix) {
  for (const auto& e : matrix.entries()) {
    impl_->CheckBodyName(e.a);
    impl_->CheckBodyName(e.b);
  }
  impl_->acm() = matrix;
  impl_->MarkDirty();
}

std::vector<AllowedCollisionMatrix::Entry> CollisionChecker::ComputeDefaultAllowedPairs(int samples, uint64_t seed) {
  if (samples < 1) throw std::logic_error("CollisionChecker::ComputeDefaultAllowedPairs: samples must be >= 1, got " + std::to_string(samples));
  impl_->EnsureReady();
  const RobotLinkPoses& poses = impl_->poses();
  const int n = static_cast<int>(impl_->bodies_.size());
  std::vector<int> count(static_cast<size_t>(n) * n, 0);
  std::vector<char> hit(count.size(), 0);
  std::mt19937_64 rng(seed);
  Eigen::VectorXd q(poses.num_positions());
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < q.size(); ++i) {
      const double lo = std::isfinite(poses.lower_limits()[i]) ? poses.lower_limits()[i] : -M_PI;
      const double hi = std::isfinite(poses.upper_limits()[i]) ? poses.upper_limits()[i] : M_PI;
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    impl_->Update(q);
    impl_->CollidingSelfBodyPairs(&hit);
    for (size_t i = 0; i < hit.size(); ++i) count[i] += hit[i];
  }
  // Candidate pairs: moving bodies with geometry, not yet allowed.
  std::vector<bool> has_shapes(n, false);
  for (const Impl::ShapeRecord* s : impl_->moving_) has_shapes[s->body] = true;
  std::vector<AllowedCollisionMatrix::Entry> out;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (!has_shapes[a] || !has_shapes[b] || impl_->allowed_[PairIndex(a, b, n)]) continue;
      const int c = count[PairIndex(a, b, n)];
      if (c == 0) {
        out.push_back({impl_->bodies_[a].name, impl_->bodies_[b].name, AllowedCollisionReason::kNever});
      } else if (c >= kAlwaysFraction * samples) {
        out.push_back({impl_->bodies_[a].name, impl_->bodies_[b].name, AllowedCollisionReason::kAlways});
      }
    }
  }
  return out;
}

CollisionResult CollisionChecker::CheckConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) {
  CollisionResult result;
  CheckConfiguration(q, &result);
  return result;
}

void CollisionChecker::CheckConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionResult* result) {
  impl_->Update(q);
  impl_->Check(result, false);
}

bool CollisionChecker::IsInCollision(const Eigen::Ref<const Eigen::VectorXd>& q) {
  impl_->Update(q);
  return impl_->Check(nullptr, true);
}

DistanceResult CollisionChecker::MinimumDistance(const Eigen::Ref<const Eigen::VectorXd>& q) {
  impl_->Update(q);
  return impl_->MinimumDistance(true);
}

DistanceResult CollisionChecker::MinimumDistanceToEnvironment(const Eigen::Ref<const Eigen::VectorXd>& q) {
  impl_->Update(q);
  return impl_->MinimumDistance(false);
}

double CollisionChecker::CalcMotionBound(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                         const Eigen::Ref<const Eigen::VectorXd>& q_b) {
  const RobotLinkPoses& poses = impl_->poses();
  poses.CheckPositions(q_a);
  poses.CheckPositions(q_b);
  const Eigen::VectorXd a = q_a, b = q_b;
  Eigen::VectorXd w;
  impl_->MotionWeights(&a, &b, &w);
  return w.dot((b - a).cwiseAbs());
}

Eigen::VectorXd CollisionChecker::CalcMotionWeights() {
  Eigen::VectorXd w;
  impl_->MotionWeights(nullptr, nullptr, &w);
  return w;
}

namespace {

void CheckMaxStep(const char* where, double max_step) {
  if (!std::isfinite(max_step) || max_step <= 0.0) {
    throw std::logic_error(std::string("CollisionChecker::") + where + ": max_step must be positive and finite, got " + Fmt(max_step) + " m");
  }
}

long StepsFor(const char* where, double bound, double max_step) {
  const double n = std::ceil(bound / max_step);
  if (!(n <= static_cast<double>(kMaxPathChecks))) {
    throw std::logic_error(std::string("CollisionChecker::") + where + ": the motion (up to " + Fmt(bound) +
                           " m of geometry travel) would need more than " + std::to_string(kMaxPathChecks) +
                           " checks at max_step " + Fmt(max_step) + " m");
  }
  return std::max(1L, static_cast<long>(n));
}

}  // namespace

PathCheckResult CollisionChecker::CheckPath(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                            const Eigen::Ref<const Eigen::VectorXd>& q_b, double max_step) {
  CheckMaxStep("CheckPath", max_step);
  impl_->poses().CheckPositions(q_a);
  impl_->poses().CheckPositions(q_b);
  Eigen::MatrixXd positions(q_a.size(), 2);
  positions.col(0) = q_a;
  positions.col(1) = q_b;
  return CheckTrajectory(positions, max_step);
}

PathCheckResult CollisionChecker::CheckTrajectory(const Eigen::Ref<const Eigen::MatrixXd>& positions, double max_step) {
  CheckMaxStep("CheckTrajectory", max_step);
  const RobotLinkPoses& poses = impl_->poses();
  if (positions.cols() < 1) throw std::logic_error("CollisionChecker::CheckTrajectory: no configurations (0 columns)");
  if (positions.rows() != poses.num_positions()) {
    throw std::logic_error("CollisionChecker::CheckTrajectory: positions has " + std::to_string(positions.rows()) +
                           " rows, expected " + std::to_string(poses.num_positions()) + " (one per position variable)");
  }
  for (Eigen::Index k = 0; k < positions.cols(); ++k) poses.CheckPositions(positions.col(k));

  // Step counts first, so a motion too long for max_step fails before any checking.
  const Eigen::Index segments = positions.cols() - 1;
  std::vector<long> steps(segments);
  long total = 0;
  for (Eigen::Index k = 0; k < segments; ++k) {
    steps[k] = StepsFor("CheckTrajectory", CalcMotionBound(positions.col(k), positions.col(k + 1)), max_step);
    total += steps[k];
    if (total > kMaxPathChecks) {
      throw std::logic_error("CollisionChecker::CheckTrajectory: the motion would need more than " +
                             std::to_string(kMaxPathChecks) + " checks at max_step " + Fmt(max_step) + " m");
    }
  }

  PathCheckResult out;
  out.num_steps = static_cast<int>(total);
  auto check = [&](const Eigen::VectorXd& q, int segment, double fraction) {
    ++out.num_checks;
    impl_->Update(q);
    if (!impl_->Check(nullptr, true)) return false;
    out.in_collision = true;
    out.segment = segment;
    out.fraction = fraction;
    out.q = q;
    impl_->Check(&out.collision, false);
    return true;
  };
  Eigen::VectorXd q = positions.col(0);
  if (check(q, 0, 0.0)) return out;
  for (Eigen::Index k = 0; k < segments; ++k) {
    const Eigen::VectorXd a = positions.col(k), b = positions.col(k + 1);
    for (long i = 1; i <= steps[k]; ++i) {
      const double s = static_cast<double>(i) / static_cast<double>(steps[k]);
      if (i == steps[k]) {
        q = b;  // exactly the waypoint
      } else {
        q = a + s * (b - a);
      }
      if (check(q, static_cast<int>(k), s)) return out;
    }
  }
  return out;
}

}  // namespace tracepick::motion
