#include "tracepick/plants/bullet/multibody_builder.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <set>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "tracepick/common/mesh_io.h"

namespace tracepick::bullet {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btMatrix3x3 ToBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
}
btTransform ToBt(const Eigen::Isometry3d& X) { return btTransform(ToBt(Eigen::Matrix3d(X.linear())), ToBt(Eigen::Vector3d(X.translation()))); }
Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Matrix3d ToEigen(const btMatrix3x3& R) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = R[i][j];
  }
  return out;
}
Eigen::Isometry3d ToEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = ToEigen(X.getBasis());
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

std::unique_ptr<btCollisionShape> MakeHull(const std::vector<Eigen::Vector3d>& points, double margin, bool polyhedral) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Eigen::Vector3d& p : points) hull->addPoint(ToBt(p), false);
  hull->recalcLocalAabb();
  hull->setMargin(margin);
  if (polyhedral) hull->initializePolyhedralFeatures();
  return hull;
}

std::unique_ptr<btCollisionShape> MakeCylinderHull(double radius, double length, double margin, int sides) {
  // Vertices on the circle of radius - margin: with the margin the corners reach the radius and
  // the flats lie within 1 - cos(pi / sides) (0.9 % for 24 sides) of it.
  const double r = radius > 2 * margin ? radius - margin : 0.5 * radius;
  const double h = length > 4 * margin ? length / 2 - margin : 0.25 * length;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * M_PI * i / sides;
    points.emplace_back(r * std::cos(a), r * std::sin(a), -h);
    points.emplace_back(r * std::cos(a), r * std::sin(a), h);
  }
  return MakeHull(points, margin);
}

namespace {

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

// One Bullet link: the URDF links merged into it, with their poses in the body frame (the frame
// of the topmost merged link, i.e. the child frame of the movable joint).
struct MergedBody {
  std::string root_link;
  int joint = -1;          // RobotModel joint index that carries it (-1 for the base)
  int parent_body = -1;    // index into the body list (-1 for the base)
  std::vector<std::pair<std::string, Eigen::Isometry3d>> links;  // name, X_BL
};

std::unique_ptr<btCollisionShape> MakeShape(const std::string& source, const std::string& where,
                                            const motion::Geometry& g) {
  switch (g.type) {
    case motion::GeometryType::kBox: {
      auto shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(g.box_size / 2.0)));
      shape->setMargin(kPrimitiveMargin);
      shape->initializePolyhedralFeatures();
      return shape;
    }
    case motion::GeometryType::kCylinder: {
      return MakeCylinderHull(g.radius, g.length, kPrimitiveMargin);
    }
    case motion::GeometryType::kSphere:
      return std::make_unique<btSphereShape>(g.radius);
    case motion::GeometryType::kMesh: {
      if (g.mesh_path.rfind("package://", 0) == 0) {
        Fail(source, where + ": mesh '" + g.mesh_filename + "': package:// URIs are not supported (no ROS here)");
      }
      if (!std::filesystem::exists(g.mesh_path)) {
        Fail(source, where + ": mesh file '" + g.mesh_path + "' does not exist");
      }
      TriangleMesh mesh;
      try {
        mesh = ReadMesh(g.mesh_path);
      } catch (const std::exception& e) {
        Fail(source, where + ": " + e.what());
      }
      std::set<std::tuple<double, double, double>> distinct;
      std::vector<Eigen::Vector3d> points;
      for (const Eigen::Vector3d& v : mesh.vertices) {
        const Eigen::Vector3d s = v.cwiseProduct(g.mesh_scale);
        if (distinct.emplace(s.x(), s.y(), s.z()).second) points.push_back(s);
      }
      if (distinct.size() < 4) {
        Fail(source, where + ": mesh '" + g.mesh_path + "' has " + std::to_string(distinct.size()) +
                         " distinct vertices; a convex hull needs >= 4");
      }
      return MakeHull(points, kMeshHullMargin);
    }
  }
  Fail(source, where + ": unknown geometry type");
}

}  // namespace

Eigen::Isometry3d MultiBodyModel::CalcBulletLinkPose(int i) const {
  const btVector3 p = body->localPosToWorld(i, btVector3(0, 0, 0));
  const btMatrix3x3 R = body->localFrameToWorld(i, btMatrix3x3::getIdentity());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = ToEigen(R);
  X.translation() = ToEigen(p);
  return X;
}

Eigen::Isometry3d MultiBodyModel::CalcLinkPose(const std::string& name) const {
  const auto it = frames.find(name);
  if (it == frames.end()) throw std::logic_error(source + ": no link named '" + name + "'");
  return CalcBulletLinkPose(it->second.bullet_link) * it->second.X_KL;
}

int MultiBodyModel::JointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return static_cast<int>(i);
  }
  throw std::logic_error(source + ": no movable joint named '" + name + "'");
}

MultiBodyModel BuildMultiBody(const motion::RobotModel& model, const std::string& source) {
  // Bodies in depth-first order (Bullet needs parents before children).
  std::vector<MergedBody> bodies;
  std::function<void(const std::string&, int, const Eigen::Isometry3d&)> visit =
      [&](const std::string& link, int body, const Eigen::Isometry3d& X_BL) {
        bodies[body].links.emplace_back(link, X_BL);
        for (const std::string& child : model.GetChildLinkNames(link)) {
          const motion::RobotJoint& joint = *model.GetParentJoint(child);
          if (joint.is_movable()) {
            MergedBody next;
            next.root_link = child;
            next.joint = model.GetJointIndex(joint.name);
            next.parent_body = body;
            bodies.push_back(next);
            visit(child, static_cast<int>(bodies.size()) - 1, Eigen::Isometry3d::Identity());
          } else {
            visit(child, body, X_BL * joint.X_PJ);
          }
        }
      };
  bodies.push_back(MergedBody{model.root_link().name, -1, -1, {}});
  visit(model.root_link().name, 0, Eigen::Isometry3d::Identity());

  MultiBodyModel out;
  out.source = source;
  const int n_links = static_cast<int>(bodies.size()) - 1;

  // Mass properties and Bullet frames K (COM, principal axes) per body.
  struct MassProps {
    double mass = 0.0;
    Eigen::Vector3d principal = Eigen::Vector3d::Zero();
    Eigen::Isometry3d X_BK = Eigen::Isometry3d::Identity();
  };
  std::vector<MassProps> props(bodies.size());
  for (size_t b = 0; b < bodies.size(); ++b) {
    double mass = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const auto& [name, X_BL] : bodies[b].links) {
      const motion::RobotLink& link = model.GetLink(name);
      mass += link.mass;
      moment += link.mass * (X_BL * link.p_LLcm);
    }
    const Eigen::Vector3d com = mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();  // about com, in B axes
    for (const auto& [name, X_BL] : bodies[b].links) {
      const motion::RobotLink& link = model.GetLink(name);
      const Eigen::Matrix3d R = X_BL.linear();
      const Eigen::Vector3d d = X_BL * link.p_LLcm - com;
      I += R * link.I_Lcm_L * R.transpose() + link.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    props[b].mass = mass;
    props[b].principal = eig.eigenvalues();
    props[b].X_BK.linear() = axes;
    props[b].X_BK.translation() = com;
    if (b > 0) {
      const std::string where = "link '" + bodies[b].root_link + "' (on movable joint '" +
                                model.joints()[bodies[b].joint].name + "')";
      if (!(mass > 0.0)) Fail(source, where + ": has no mass; a moving link needs mass > 0 in the physics");
      if (!(props[b].principal.minCoeff() > 1e-12 * std::max(1.0, props[b].principal.maxCoeff()))) {
        Fail(source, where + ": bad inertia: a principal moment is zero (" + std::to_string(props[b].principal.minCoeff()) +
                         " kg m^2); a moving link needs a positive definite inertia");
      }
    }
  }
  // A fixed base's mass does not matter but Bullet wants positive values.
  const double base_mass = props[0].mass > 0.0 ? props[0].mass : 1.0;
  Eigen::Vector3d base_inertia = props[0].principal.cwiseMax(1e-6);

  out.body = std::make_unique<btMultiBody>(n_links, base_mass, ToBt(base_inertia), /*fixedBase=*/true,
                                           /*canSleep=*/false);
  out.body->setBaseWorldTransform(ToBt(props[0].X_BK));  // R = W: the base frame at its URDF pose
  for (int i = 0; i < n_links; ++i) {
    const MergedBody& child = bodies[i + 1];
    const MergedBody& parent = bodies[child.parent_body];
    const motion::RobotJoint& joint = model.joints()[child.joint];
    // The joint frame J in the parent body: X_BP_J = X_BP_P X_PJ.
    Eigen::Isometry3d X_BP_P = Eigen::Isometry3d::Identity();
    for (const auto& [name, X] : parent.links) {
      if (name == joint.parent_link) X_BP_P = X;
    }
    const Eigen::Isometry3d X_BP_J = X_BP_P * joint.X_PJ;
    const Eigen::Isometry3d& X_BP_KP = props[child.parent_body].X_BK;
    const Eigen::Isometry3d& X_BC_KC = props[i + 1].X_BK;  // C = BC origin (= J at q = 0)
    const Eigen::Matrix3d R_KC_KP = X_BC_KC.linear().transpose() * X_BP_J.linear().transpose() * X_BP_KP.linear();
    btQuaternion rot_parent_to_this;
    ToBt(R_KC_KP).getRotation(rot_parent_to_this);
    const Eigen::Vector3d axis_KC = X_BC_KC.linear().transpose() * joint.axis;
    const Eigen::Vector3d p_KP_pivot = X_BP_KP.inverse() * X_BP_J.translation();
    const Eigen::Vector3d p_pivot_KC_in_KC = X_BC_KC.linear().transpose() * X_BC_KC.translation();
    const btVector3 inertia = ToBt(props[i + 1].principal);
    if (joint.type == motion::JointType::kPrismatic) {
      out.body->setupPrismatic(i, props[i + 1].mass, inertia, child.parent_body - 1, rot_parent_to_this, ToBt(axis_KC),
                               ToBt(p_KP_pivot), ToBt(p_pivot_KC_in_KC), /*disableParentCollision=*/true);
    } else {
      out.body->setupRevolute(i, props[i + 1].mass, inertia, child.parent_body - 1, rot_parent_to_this, ToBt(axis_KC),
                              ToBt(p_KP_pivot), ToBt(p_pivot_KC_in_KC), /*disableParentCollision=*/true);
    }
    MultiBodyJoint info;
    info.name = joint.name;
    info.type = joint.type;
    info.lower = joint.lower;
    info.upper = joint.upper;
    info.velocity_limit = joint.velocity_limit;
    info.effort_limit = joint.effort_limit;
    info.mimic = joint.mimic;
    out.joints.push_back(info);
  }
  out.body->finalizeMultiDof();
  // Physics as the URDF says: no artificial damping, no velocity cap beyond instability checks.
  out.body->setLinearDamping(0.0);
  out.body->setAngularDamping(0.0);
  out.body->setMaxCoordinateVelocity(100.0);
  out.body->setHasSelfCollision(false);

  // Collision shapes per body, in the Bullet link frame K; vacuum cups apart (MountPad).
  out.link_shapes.resize(bodies.size());
  out.fixed_shapes.resize(bodies.size());
  for (auto& per_body : out.pad_shapes) per_body.resize(bodies.size());
  for (size_t b = 0; b < bodies.size(); ++b) {
    const Eigen::Isometry3d X_KB = props[b].X_BK.inverse();
    for (const auto& [name, X_BL] : bodies[b].links) {
      out.frames[name] = LinkFrame{static_cast<int>(b) - 1, X_KB * X_BL};
      const motion::RobotLink& link = model.GetLink(name);
      for (size_t s = 0; s < link.collisions.size(); ++s) {
        const motion::Shape& shape = link.collisions[s];
        const std::string where = "link '" + name + "': collision " + std::to_string(s) +
                                  (shape.name.empty() ? "" : " ('" + shape.name + "')");
        std::unique_ptr<btCollisionShape> child = MakeShape(source, where, shape.geometry);
        if (!out.link_shapes[b]) out.link_shapes[b] = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
        const MultiBodyModel::LinkShape entry{ToBt(X_KB * X_BL * shape.X_LG), child.get()};
        if (const std::optional<plants::PadSize> pad = plants::PadOfCollision(shape.name)) {
          out.pad_shapes[static_cast<int>(*pad)][b].push_back(entry);
        } else {
          out.fixed_shapes[b].push_back(entry);
          out.link_shapes[b]->addChildShape(entry.X_KG, entry.shape);
        }
        out.child_shapes.push_back(std::move(child));
      }
    }
  }
  bool has_cups = false;
  for (const auto& per_body : out.pad_shapes) {
    for (const auto& shapes : per_body) has_cups |= !shapes.empty();
  }
  if (has_cups) out.RebuildCompounds(plants::PadSize::kLarge);
  return out;
}

bool MultiBodyModel::MountPad(plants::PadSize pad) {
  if (!mounted_pad || *mounted_pad == pad) return false;
  RebuildCompounds(pad);
  return true;
}

void MultiBodyModel::RebuildCompounds(plants::PadSize pad) {
  for (size_t b = 0; b < link_shapes.size(); ++b) {
    bool has_cup = false;
    for (const auto& per_body : pad_shapes) has_cup |= !per_body[b].empty();
    if (!has_cup) continue;
    btCompoundShape& compound = *link_shapes[b];
    while (compound.getNumChildShapes() > 0) compound.removeChildShapeByIndex(compound.getNumChildShapes() - 1);
    for (const LinkShape& s : fixed_shapes[b]) compound.addChildShape(s.X_KG, s.shape);
    for (const LinkShape& s : pad_shapes[static_cast<int>(pad)][b]) compound.addChildShape(s.X_KG, s.shape);
    compound.recalculateLocalAabb();  // (adding only grows it)
  }
  mounted_pad = pad;
}

}  // namespace tracepick::bullet
