#include "tracepick/systems/motion/kinematics/robot_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

namespace tracepick::motion {
namespace {

std::string Fmt(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string Fmt(const Eigen::Vector3d& v) { return Fmt(v.x()) + " " + Fmt(v.y()) + " " + Fmt(v.z()); }

bool IsFinite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

// Throws with the model's context prefix, so every message names where the data came from.
[[noreturn]] void Fail(const std::string& context, const std::string& what) {
  throw std::runtime_error(context + ": " + what);
}

void CheckGeometry(const std::string& context, const std::string& where, const Geometry& g) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  switch (g.type) {
    case GeometryType::kBox:
      if (!(positive(g.box_size.x()) && positive(g.box_size.y()) && positive(g.box_size.z()))) {
        Fail(context, where + ": box size must be positive and finite, got " + Fmt(g.box_size));
      }
      return;
    case GeometryType::kCylinder:
      if (!positive(g.radius) || !positive(g.length)) {
        Fail(context, where + ": cylinder radius and length must be positive and finite, got radius " +
                          Fmt(g.radius) + ", length " + Fmt(g.length));
      }
      return;
    case GeometryType::kSphere:
      if (!positive(g.radius)) Fail(context, where + ": sphere radius must be positive and finite, got " + Fmt(g.radius));
      return;
    case GeometryType::kMesh:
      if (g.mesh_filename.empty()) Fail(context, where + ": mesh has no file name");
      if (!(positive(g.mesh_scale.x()) && positive(g.mesh_scale.y()) && positive(g.mesh_scale.z()))) {
        Fail(context, where + ": mesh scale must be positive and finite, got " + Fmt(g.mesh_scale));
      }
      return;
  }
}

void CheckShapes(const std::string& context, const RobotLink& link, const std::vector<Shape>& shapes, const char* kind) {
  for (size_t i = 0; i < shapes.size(); ++i) {
    const std::string where = "link '" + link.name + "': " + kind + " " + std::to_string(i) +
                              (shapes[i].name.empty() ? "" : " ('" + shapes[i].name + "')");
    if (!IsFinite(shapes[i].X_LG)) Fail(context, where + ": origin is not finite");
    CheckGeometry(context, where, shapes[i].geometry);
  }
}

void CheckInertia(const std::string& context, const RobotLink& link) {
  const std::string where = "link '" + link.name + "'";
  if (!std::isfinite(link.mass) || link.mass < 0.0) {
    Fail(context, where + ": mass must be finite and >= 0, got " + Fmt(link.mass) + " kg");
  }
  if (!link.p_LLcm.allFinite()) Fail(context, where + ": centre of mass is not finite");
  const Eigen::Matrix3d& I = link.I_Lcm_L;
  if (!I.allFinite()) Fail(context, where + ": inertia is not finite");
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) Fail(context, where + ": inertia is not symmetric");
  // Principal moments must be >= 0 and obey the triangle inequality (a real mass distribution);
  // the tolerance allows for rounding in the printed values.
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
  const double tol = 1e-9 * std::max(scale, 1e-12);
  if (m.minCoeff() < -tol || m[0] + m[1] < m[2] - tol) {
    Fail(context, where + ": inertia is not physically valid (principal moments " + Fmt(m) +
                      " kg m^2 must be >= 0 and satisfy the triangle inequality)");
  }
}

void CheckJoint(const std::string& context, RobotJoint& joint) {
  const std::string where = "joint '" + joint.name + "'";
  if (!IsFinite(joint.X_PJ)) Fail(context, where + ": origin is not finite");
  if (joint.is_movable()) {
    const double norm = joint.axis.norm();
    if (!std::isfinite(norm) || norm < 1e-9) Fail(context, where + ": axis must be non-zero and finite, got " + Fmt(joint.axis));
    joint.axis /= norm;
  }
  if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) {
    if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || joint.lower > joint.upper) {
      Fail(context, where + ": position limits must be finite with lower <= upper, got [" + Fmt(joint.lower) + ", " +
                        Fmt(joint.upper) + "]");
    }
  }
  if (joint.type == JointType::kContinuous) {
    joint.lower = -RobotJoint::kInf;
    joint.upper = RobotJoint::kInf;
  }
  if (std::isnan(joint.velocity_limit) || joint.velocity_limit < 0.0) {
    Fail(context, where + ": velocity limit must be >= 0, got " + Fmt(joint.velocity_limit));
  }
  if (std::isnan(joint.effort_limit) || joint.effort_limit < 0.0) {
    Fail(context, where + ": effort limit must be >= 0, got " + Fmt(joint.effort_limit));
  }
  if (!std::isfinite(joint.damping) || !std::isfinite(joint.friction) || joint.damping < 0.0 || joint.friction < 0.0) {
    Fail(context, where + ": damping and friction must be finite and >= 0");
  }
}

}  // namespace

const char* to_string(GeometryType type) {
  switch (type) {
    case GeometryType::kBox: return "box";
    case GeometryType::kCylinder: return "cylinder";
    case GeometryType::kSphere: return "sphere";
    case GeometryType::kMesh: return "mesh";
  }
  return "?";
}

const char* to_string(JointType type) {
  switch (type) {
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFixed: return "fixed";
  }
  return "?";
}

Geometry Geometry::Box(double x, double y, double z) {
  Geometry g;
  g.type = GeometryType::kBox;
  g.box_size = Eigen::Vector3d(x, y, z);
  return g;
}

Geometry Geometry::Cylinder(double radius, double length) {
  Geometry g;
  g.type = GeometryType::kCylinder;
  g.radius = radius;
  g.length = length;
  return g;
}

Geometry Geometry::Sphere(double radius) {
  Geometry g;
  g.type = GeometryType::kSphere;
  g.radius = radius;
  return g;
}

Geometry Geometry::Mesh(const std::string& path, const Eigen::Vector3d& scale) {
  Geometry g;
  g.type = GeometryType::kMesh;
  g.mesh_filename = path;
  g.mesh_path = path;
  g.mesh_scale = scale;
  return g;
}

Eigen::Isometry3d RobotJoint::CalcJointMotion(double q) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (type == JointType::kRevolute || type == JointType::kContinuous) {
    X.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  } else if (type == JointType::kPrismatic) {
    X.translation() = q * axis;
  }
  return X;
}

RobotModel::RobotModel(std::string name, std::vector<RobotLink> links, std::vector<RobotJoint> joints)
    : RobotModel(std::move(name), std::move(links), std::move(joints), std::string()) {}

RobotModel::RobotModel(std::string name, std::vector<RobotLink> links, std::vector<RobotJoint> joints,
                       std::string context)
    : name_(std::move(name)), links_(std::move(links)), joints_(std::move(joints)) {
  if (context.empty()) context = "robot model '" + name_ + "'";
  if (links_.empty()) Fail(context, "has no links");

  for (size_t i = 0; i < links_.size(); ++i) {
    const RobotLink& link = links_[i];
    if (link.name.empty()) Fail(context, "link " + std::to_string(i) + " has an empty name");
    if (!link_index_.emplace(link.name, static_cast<int>(i)).second) Fail(context, "link '" + link.name + "' is not unique");
    CheckInertia(context, link);
    CheckShapes(context, link, link.collisions, "collision");
    CheckShapes(context, link, link.visuals, "visual");
  }

  parent_joint_.assign(links_.size(), -1);
  parent_link_.resize(joints_.size());
  child_link_.resize(joints_.size());
  for (size_t j = 0; j < joints_.size(); ++j) {
    RobotJoint& joint = joints_[j];
    if (joint.name.empty()) Fail(context, "joint " + std::to_string(j) + " has an empty name");
    if (!joint_index_.emplace(joint.name, static_cast<int>(j)).second) Fail(context, "joint '" + joint.name + "' is not unique");
    const auto parent = link_index_.find(joint.parent_link);
    const auto child = link_index_.find(joint.child_link);
    if (parent == link_index_.end()) Fail(context, "joint '" + joint.name + "': parent link '" + joint.parent_link + "' does not exist");
    if (child == link_index_.end()) Fail(context, "joint '" + joint.name + "': child link '" + joint.child_link + "' does not exist");
    if (parent->second == child->second) Fail(context, "joint '" + joint.name + "' connects link '" + joint.parent_link + "' to itself");
    if (parent_joint_[child->second] >= 0) {
      Fail(context, "link '" + joint.child_link + "' is the child of two joints ('" + joints_[parent_joint_[child->second]].name +
                        "' and '" + joint.name + "')");
    }
    parent_joint_[child->second] = static_cast<int>(j);
    parent_link_[j] = parent->second;
    child_link_[j] = child->second;
    CheckJoint(context, joint);
  }

  std::vector<int> roots;
  for (size_t i = 0; i < links_.size(); ++i) {
    if (parent_joint_[i] < 0) roots.push_back(static_cast<int>(i));
  }
  if (roots.empty()) Fail(context, "has no root link (the joints form a cycle)");
  if (roots.size() > 1) {
    Fail(context, "has more than one root link ('" + links_[roots[0]].name + "' and '" + links_[roots[1]].name +
                      "'): every link but one must be the child of a joint");
  }
  root_ = roots[0];
  // With one parent per link and one root, a link that cannot reach the root lies on a cycle.
  for (size_t i = 0; i < links_.size(); ++i) {
    int link = static_cast<int>(i);
    for (size_t steps = 0; link != root_; ++steps) {
      if (steps > links_.size()) Fail(context, "link '" + links_[i].name + "' is on a cycle of joints");
      link = parent_link_[parent_joint_[link]];
    }
  }

  for (const RobotJoint& joint : joints_) {
    if (!joint.mimic) continue;
    const std::string where = "joint '" + joint.name + "': mimic";
    const auto master = joint_index_.find(joint.mimic->joint);
    if (master == joint_index_.end()) Fail(context, where + " joint '" + joint.mimic->joint + "' does not exist");
    const RobotJoint& m = joints_[master->second];
    if (&m == &joint) Fail(context, where + " names the joint itself");
    if (!joint.is_movable() || !m.is_movable()) Fail(context, where + ": both joints must be movable");
    if (m.mimic) Fail(context, where + " joint '" + m.name + "' is itself a mimic (chains are not supported)");
    if (!std::isfinite(joint.mimic->multiplier) || !std::isfinite(joint.mimic->offset)) {
      Fail(context, where + ": multiplier and offset must be finite");
    }
  }
}

int RobotModel::num_movable_joints() const {
  int n = 0;
  for (const RobotJoint& joint : joints_) n += joint.is_movable() ? 1 : 0;
  return n;
}

int RobotModel::GetLinkIndex(const std::string& name) const {
  const auto it = link_index_.find(name);
  if (it == link_index_.end()) throw std::logic_error("robot model '" + name_ + "' has no link or frame '" + name + "'");
  return it->second;
}

int RobotModel::GetJointIndex(const std::string& name) const {
  const auto it = joint_index_.find(name);
  if (it == joint_index_.end()) throw std::logic_error("robot model '" + name_ + "' has no joint '" + name + "'");
  return it->second;
}

const RobotJoint* RobotModel::GetParentJoint(const std::string& link) const {
  const int j = parent_joint_[GetLinkIndex(link)];
  return j < 0 ? nullptr : &joints_[j];
}

std::vector<std::string> RobotModel::GetChildLinkNames(const std::string& link) const {
  const int index = GetLinkIndex(link);
  std::vector<std::string> children;
  for (size_t j = 0; j < joints_.size(); ++j) {
    if (parent_link_[j] == index) children.push_back(links_[child_link_[j]].name);
  }
  return children;
}

bool RobotModel::IsAncestor(const std::string& ancestor, const std::string& descendant) const {
  const int a = GetLinkIndex(ancestor);
  for (int link = GetLinkIndex(descendant);; link = parent_link_[parent_joint_[link]]) {
    if (link == a) return true;
    if (link == root_) return false;
  }
}

std::vector<int> RobotModel::GetJointPath(const std::string& ancestor, const std::string& descendant) const {
  const int a = GetLinkIndex(ancestor);
  std::vector<int> path;
  for (int link = GetLinkIndex(descendant); link != a; link = parent_link_[parent_joint_[link]]) {
    if (link == root_) {
      throw std::logic_error("robot model '" + name_ + "': link '" + ancestor + "' is not an ancestor of '" + descendant +
                             "' (a chain runs from a link down to one below it)");
    }
    path.push_back(parent_joint_[link]);
  }
  return {path.rbegin(), path.rend()};
}

Eigen::Isometry3d RobotModel::CalcFixedPose(const std::string& ancestor, const std::string& descendant) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int j : GetJointPath(ancestor, descendant)) {
    if (joints_[j].is_movable()) {
      throw std::logic_error("robot model '" + name_ + "': the pose of '" + descendant + "' in '" + ancestor +
                             "' is not fixed: it depends on " + to_string(joints_[j].type) + " joint '" +
                             joints_[j].name + "'");
    }
    X = X * joints_[j].X_PJ;
  }
  return X;
}

std::vector<std::string> RobotModel::GetMovableJointNames() const {
  std::vector<std::string> names;
  for (const RobotJoint& joint : joints_) {
    if (joint.is_movable()) names.push_back(joint.name);
  }
  return names;
}

double RobotModel::CalcTotalMass() const {
  double mass = 0.0;
  for (const RobotLink& link : links_) mass += link.mass;
  return mass;
}

}  // namespace tracepick::motion
