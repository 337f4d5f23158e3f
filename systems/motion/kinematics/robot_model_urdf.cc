// RobotModel::FromUrdf*: the only place that sees urdfdom (and its tinyxml and console_bridge),
// so the public headers stay free of them.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion {
namespace {

// urdfdom reports problems only by logging through console_bridge, and for some bad elements
// (an <inertial> without <inertia>, a <collision> with a bad <geometry>) it logs an error and
// still returns a model without them. This handler collects the errors of one parse so that
// every one of them fails the load; other messages go on to the previous handler.
class CollectingHandler final : public console_bridge::OutputHandler {
 public:
  explicit CollectingHandler(console_bridge::OutputHandler* previous) : previous_(previous) {}

  void log(const std::string& text, console_bridge::LogLevel level, const char* filename, int line) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors_.push_back(text);
    } else if (previous_ != nullptr) {
      previous_->log(text, level, filename, line);
    }
  }

  const std::vector<std::string>& errors() const { return errors_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::vector<std::string> errors_;
};

// console_bridge's handler and level are process-wide: parses take turns. A message that another
// thread logs through console_bridge during a parse would be collected too (harmless: the parse
// then fails with that message).
std::mutex& ParseMutex() {
  static std::mutex mutex;
  return mutex;
}

class ScopedLogCapture {
 public:
  ScopedLogCapture() : level_(console_bridge::getLogLevel()), handler_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(&handler_);
    if (level_ > console_bridge::CONSOLE_BRIDGE_LOG_ERROR) console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~ScopedLogCapture() {
    console_bridge::restorePreviousOutputHandler();
    console_bridge::setLogLevel(level_);
  }
  ScopedLogCapture(const ScopedLogCapture&) = delete;
  ScopedLogCapture& operator=(const ScopedLogCapture&) = delete;

  const std::vector<std::string>& errors() const { return handler_.errors(); }

 private:
  console_bridge::LogLevel level_;
  CollectingHandler handler_;
};

std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts) out += (out.empty() ? "" : "; ") + part;
  return out;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // A NaN or zero quaternion becomes a NaN rotation, so the model's finiteness check names it.
  const double norm = q.norm();
  if (norm > 0.0) {
    X.linear() = Eigen::Quaterniond(q.coeffs() / norm).toRotationMatrix();
  } else {
    X.linear().setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

Eigen::Vector3d ToVector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::string ResolveMeshPath(const std::string& filename, const std::string& base_dir) {
  static const std::string kFile = "file://";
  if (filename.rfind("package://", 0) == 0) return filename;
  std::string path = filename.rfind(kFile, 0) == 0 ? filename.substr(kFile.size()) : filename;
  if (!base_dir.empty() && !path.empty() && std::filesystem::path(path).is_relative()) {
    path = (std::filesystem::path(base_dir) / path).lexically_normal().string();
  }
  return path;
}

Geometry ToGeometry(const urdf::Geometry& g, const std::string& base_dir) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      return Geometry::Box(box.dim.x, box.dim.y, box.dim.z);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
      return Geometry::Cylinder(cylinder.radius, cylinder.length);
    }
    case urdf::Geometry::SPHERE:
      return Geometry::Sphere(static_cast<const urdf::Sphere&>(g).radius);
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      Geometry out = Geometry::Mesh(mesh.filename, ToVector(mesh.scale));
      out.mesh_path = ResolveMeshPath(mesh.filename, base_dir);
      return out;
    }
  }
  throw std::runtime_error("unknown urdfdom geometry type");
}

template <typename UrdfShape>
std::vector<Shape> ToShapes(const std::vector<std::shared_ptr<UrdfShape>>& shapes, const std::string& base_dir) {
  std::vector<Shape> out;
  for (const auto& shape : shapes) {
    if (!shape || !shape->geometry) continue;  // urdfdom logged an error for it: the load fails
    out.push_back(Shape{shape->name, ToIsometry(shape->origin), ToGeometry(*shape->geometry, base_dir)});
  }
  return out;
}

RobotLink ToLink(const urdf::Link& in, const std::string& base_dir) {
  RobotLink link;
  link.name = in.name;
  if (in.inertial) {
    const urdf::Inertial& inertial = *in.inertial;
    const Eigen::Isometry3d X_LI = ToIsometry(inertial.origin);
    Eigen::Matrix3d I_I;
    I_I << inertial.ixx, inertial.ixy, inertial.ixz,  //
        inertial.ixy, inertial.iyy, inertial.iyz,      //
        inertial.ixz, inertial.iyz, inertial.izz;
    link.mass = inertial.mass;
    link.p_LLcm = X_LI.translation();
    link.I_Lcm_L = X_LI.linear() * I_I * X_LI.linear().transpose();
  }
  link.collisions = ToShapes(in.collision_array, base_dir);
  link.visuals = ToShapes(in.visual_array, base_dir);
  return link;
}

RobotJoint ToJoint(const urdf::Joint& in, const std::string& context) {
  RobotJoint joint;
  joint.name = in.name;
  joint.parent_link = in.parent_link_name;
  joint.child_link = in.child_link_name;
  joint.X_PJ = ToIsometry(in.parent_to_joint_origin_transform);
  joint.axis = ToVector(in.axis);
  switch (in.type) {
    case urdf::Joint::REVOLUTE: joint.type = JointType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: joint.type = JointType::kContinuous; break;
    case urdf::Joint::PRISMATIC: joint.type = JointType::kPrismatic; break;
    case urdf::Joint::FIXED: joint.type = JointType::kFixed; break;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
      throw std::runtime_error(context + ": joint '" + in.name + "': type '" +
                               (in.type == urdf::Joint::FLOATING ? "floating" : "planar") +
                               "' is not supported (use revolute, continuous, prismatic or fixed)");
    default:
      throw std::runtime_error(context + ": joint '" + in.name + "' has an unknown type");
  }
  if (in.limits) {
    if (joint.type != JointType::kContinuous) {
      joint.lower = in.limits->lower;
      joint.upper = in.limits->upper;
    }
    joint.velocity_limit = in.limits->velocity;
    joint.effort_limit = in.limits->effort;
  }
  if (in.dynamics) {
    joint.damping = in.dynamics->damping;
    joint.friction = in.dynamics->friction;
  }
  if (in.mimic) joint.mimic = JointMimic{in.mimic->joint_name, in.mimic->multiplier, in.mimic->offset};
  return joint;
}

// Element names in document order (urdfdom keeps links and joints in name-sorted maps).
std::vector<std::string> NamesInOrder(const TiXmlElement* robot, const char* tag) {
  std::vector<std::string> names;
  for (const TiXmlElement* e = robot->FirstChildElement(tag); e != nullptr; e = e->NextSiblingElement(tag)) {
    const char* name = e->Attribute("name");
    if (name != nullptr) names.emplace_back(name);
  }
  return names;
}

}  // namespace

RobotModel RobotModel::FromUrdfString(const std::string& urdf_xml, const std::string& source_name) {
  return FromUrdf(urdf_xml, source_name, "");
}

RobotModel RobotModel::FromUrdf(const std::string& urdf_xml, const std::string& source_name,
                                const std::string& base_dir) {
  const std::string context = "URDF '" + source_name + "'";

  // tinyxml first: urdfdom's own XML message has no line number.
  TiXmlDocument document;
  document.Parse(urdf_xml.c_str());
  if (document.Error()) {
    throw std::runtime_error(context + ": XML error at line " + std::to_string(document.ErrorRow()) + ", column " +
                             std::to_string(document.ErrorCol()) + ": " + document.ErrorDesc());
  }
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) throw std::runtime_error(context + ": no <robot> element");

  urdf::ModelInterfaceSharedPtr model;
  {
    std::lock_guard<std::mutex> lock(ParseMutex());
    ScopedLogCapture capture;
    model = urdf::parseURDF(urdf_xml);
    if (!capture.errors().empty()) throw std::runtime_error(context + ": " + Join(capture.errors()));
  }
  if (!model) throw std::runtime_error(context + ": urdfdom could not parse it");

  std::vector<RobotLink> links;
  for (const std::string& name : NamesInOrder(robot, "link")) {
    const urdf::LinkConstSharedPtr link = model->getLink(name);
    if (link) links.push_back(ToLink(*link, base_dir));
  }
  std::vector<RobotJoint> joints;
  for (const std::string& name : NamesInOrder(robot, "joint")) {
    const urdf::JointConstSharedPtr joint = model->getJoint(name);
    if (joint) joints.push_back(ToJoint(*joint, context));
  }
  return RobotModel(model->getName(), std::move(links), std::move(joints), context);
}

RobotModel RobotModel::FromUrdfFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw std::runtime_error("URDF file '" + path + "' does not exist");
  if (std::filesystem::is_directory(path, error)) throw std::runtime_error("URDF file '" + path + "' is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open URDF file '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read URDF file '" + path + "'");
  return FromUrdf(text.str(), path, std::filesystem::absolute(path).parent_path().string());
}

}  // namespace tracepick::motion
