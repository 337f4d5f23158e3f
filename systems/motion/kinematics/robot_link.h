#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tracepick::motion {

enum class GeometryType { kBox, kCylinder, kSphere, kMesh };

/// "box", "cylinder", "sphere" or "mesh".
const char* to_string(GeometryType type);

/// One primitive or mesh, in its own frame G (URDF conventions: a box is centred on G; a
/// cylinder is centred on G with its axis along G's z). SI units.
struct Geometry {
  GeometryType type = GeometryType::kSphere;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< box: full edge lengths along x, y, z
  double radius = 0.0;                                 ///< cylinder, sphere
  double length = 0.0;                                 ///< cylinder, along G's z
  std::string mesh_filename;                           ///< mesh: as written in the URDF
  /// mesh: a path to open. Relative names and file:// URIs are resolved against the URDF file's
  /// folder; package:// URIs are kept as written (no ROS here: the consumer resolves them).
  std::string mesh_path;
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();

  static Geometry Box(double x, double y, double z);
  static Geometry Cylinder(double radius, double length);
  static Geometry Sphere(double radius);
  static Geometry Mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
};

/// A collision or visual shape attached to a link L: `X_LG` is the pose of its geometry frame G.
struct Shape {
  std::string name;  ///< the URDF name attribute, or "" when it has none
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  Geometry geometry;
};

/// A rigid body of a RobotModel, in its own frame L (for a URDF link, the frame of the joint
/// that carries it). A link without mass (URDF: no <inertial>) is a named frame such as tcp.
struct RobotLink {
  std::string name;
  double mass = 0.0;                                  ///< kg, >= 0
  Eigen::Vector3d p_LLcm = Eigen::Vector3d::Zero();   ///< centre of mass in L
  Eigen::Matrix3d I_Lcm_L = Eigen::Matrix3d::Zero();  ///< rotational inertia about the CoM, in L axes (kg m^2)
  std::vector<Shape> collisions;
  std::vector<Shape> visuals;

  bool is_massless() const { return mass == 0.0; }
};

}  // namespace tracepick::motion
