#include "tracepick/plants/parts/part_catalogue.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "tracepick/common/mesh_io.h"
#include "tracepick/plants/parts/mass_properties.h"
#include "tracepick/plants/parts/part_builder.h"
#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::parts {
namespace {

namespace fs = std::filesystem;

// Error context: "<file>: part 'name' (entry i, line n)" and the field being read.
class Where {
 public:
  Where(std::string file, std::string entry) : file_(std::move(file)), entry_(std::move(entry)) {}
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field, const std::string& problem) const {
    std::ostringstream msg;
    msg << file_;
    if (node.IsDefined() && node.Mark().line >= 0) msg << ":" << node.Mark().line + 1;
    msg << ": " << entry_;
    if (!field.empty()) msg << ": field '" << field << "'";
    msg << ": " << problem;
    throw std::runtime_error(msg.str());
  }

 private:
  std::string file_, entry_;
};

void CheckKeys(const Where& where, const YAML::Node& map, const std::string& field, const std::set<std::string>& allowed) {
  if (!map.IsMap()) where.Fail(map, field, "must be a map");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      where.Fail(kv.first, field.empty() ? key : field + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

double Number(const Where& where, const YAML::Node& node, const std::string& field) {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    where.Fail(node, field, "must be a number, got '" + (node.IsScalar() ? node.Scalar() : std::string("?")) + "'");
  }
  if (!std::isfinite(value)) where.Fail(node, field, "must be finite");
  return value;
}

double Positive(const Where& where, const YAML::Node& node, const std::string& field) {
  const double value = Number(where, node, field);
  if (!(value > 0.0)) where.Fail(node, field, "must be > 0, got " + node.Scalar());
  return value;
}

Eigen::Vector3d Vector3(const Where& where, const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) where.Fail(node, field, "must be a list of 3 numbers");
  return {Number(where, node[0], field), Number(where, node[1], field), Number(where, node[2], field)};
}

Eigen::Isometry3d Pose(const Where& where, const YAML::Node& node, const std::string& field) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (node["xyz"]) X.translation() = Vector3(where, node["xyz"], field + ".xyz");
  if (node["rpy"]) {  // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)
    const Eigen::Vector3d rpy = Vector3(where, node["rpy"], field + ".rpy");
    X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  }
  return X;
}

// A box / cylinder / sphere description: {shape, size | radius [+ length], [xyz, rpy]}.
CollisionPrimitive Primitive(const Where& where, const YAML::Node& node, const std::string& field, bool with_pose) {
  if (!node.IsMap()) where.Fail(node, field, "must be a map with a 'shape'");
  if (!node["shape"]) where.Fail(node, field, "needs 'shape' (box, cylinder or sphere)");
  const std::string shape = node["shape"].as<std::string>();
  std::set<std::string> keys{"shape"};
  if (with_pose) keys.insert({"xyz", "rpy"});
  CollisionPrimitive g;
  auto need = [&](const char* key) {
    if (!node[key]) where.Fail(node, field, std::string("a ") + shape + " needs '" + key + "'");
    return node[key];
  };
  if (shape == "box") {
    keys.insert("size");
    CheckKeys(where, node, field, keys);
    g.kind = CollisionPrimitive::Kind::kBox;
    g.size = Vector3(where, need("size"), field + ".size");
    if (!(g.size.array() > 0.0).all()) where.Fail(node["size"], field + ".size", "every extent must be > 0");
  } else if (shape == "cylinder") {
    keys.insert({"radius", "length"});
    CheckKeys(where, node, field, keys);
    g.kind = CollisionPrimitive::Kind::kCylinder;
    const double r = Positive(where, need("radius"), field + ".radius");
    g.size = Eigen::Vector3d(r, r, Positive(where, need("length"), field + ".length"));
  } else if (shape == "sphere") {
    keys.insert("radius");
    CheckKeys(where, node, field, keys);
    g.kind = CollisionPrimitive::Kind::kSphere;
    g.size = Eigen::Vector3d::Constant(Positive(where, need("radius"), field + ".radius"));
  } else {
    where.Fail(node["shape"], field + ".shape", "unknown shape '" + shape + "' (box, cylinder or sphere)");
  }
  if (with_pose) g.X_PG = Pose(where, node, field);
  return g;
}

TriangleMesh PrimitiveMesh(const CollisionPrimitive& g) {
  switch (g.kind) {
    case CollisionPrimitive::Kind::kBox: return BoxMesh(g.size);
    case CollisionPrimitive::Kind::kCylinder: return CylinderMesh(g.size.x(), g.size.z(), 48);
    case CollisionPrimitive::Kind::kSphere: return SphereMesh(g.size.x(), 24, 48);
    case CollisionPrimitive::Kind::kConvexHull: break;
  }
  throw std::logic_error("PrimitiveMesh: not a primitive");
}

PartType LoadEntry(const std::string& yaml_path, const YAML::Node& entry, int index) {
  const Where anonymous(yaml_path, "entry " + std::to_string(index));
  if (!entry.IsMap()) anonymous.Fail(entry, "", "each part must be a map");
  if (!entry["name"] || !entry["name"].IsScalar() || entry["name"].Scalar().empty()) {
    anonymous.Fail(entry, "name", "missing or empty");
  }
  PartSpec spec;
  spec.name = entry["name"].Scalar();
  const Where where(yaml_path, "part '" + spec.name + "' (entry " + std::to_string(index) + ")");
  CheckKeys(where, entry, "",
            {"name", "material", "mesh", "primitive", "scale", "density", "mass", "friction", "restitution", "color",
             "collision"});

  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  if (const YAML::Node s = entry["scale"]) {
    if (s.IsSequence()) {
      scale = Vector3(where, s, "scale");
      if (!(scale.array() > 0.0).all()) where.Fail(s, "scale", "every factor must be > 0");
    } else {
      scale.setConstant(Positive(where, s, "scale"));
    }
  }
  const bool uniform = scale.x() == scale.y() && scale.y() == scale.z();

  std::optional<CollisionPrimitive> primitive;
  if (entry["mesh"].IsDefined() == entry["primitive"].IsDefined()) {
    where.Fail(entry, "mesh", "give exactly one of 'mesh' (STL/OBJ file) and 'primitive'");
  }
  if (const YAML::Node m = entry["mesh"]) {
    fs::path file = m.as<std::string>();
    if (file.is_relative()) file = fs::path(yaml_path).parent_path() / file;
    if (!fs::is_regular_file(file)) where.Fail(m, "mesh", "file '" + file.string() + "' does not exist");
    try {
      spec.mesh_M = ReadMesh(file.string());
    } catch (const std::exception& e) {
      where.Fail(m, "mesh", e.what());
    }
    spec.mesh_M = spec.mesh_M.Transformed(Eigen::Isometry3d::Identity(), scale);
    try {  // open (a hole) or inward wound: no volume, so no mass
      ComputeMassProperties(spec.mesh_M, 1.0, "'" + file.string() + "'");
    } catch (const std::exception& e) {
      where.Fail(m, "mesh", e.what());
    }
  } else {
    primitive = Primitive(where, entry["primitive"], "primitive", false);
    if (!uniform && primitive->kind != CollisionPrimitive::Kind::kBox) {
      where.Fail(entry["scale"], "scale", "a cylinder or sphere primitive needs a uniform scale");
    }
    primitive->size = primitive->size.cwiseProduct(primitive->kind == CollisionPrimitive::Kind::kBox
                                                       ? scale
                                                       : Eigen::Vector3d::Constant(scale.x()));
    spec.mesh_M = PrimitiveMesh(*primitive);
  }

  const bool has_density = entry["density"].IsDefined(), has_mass = entry["mass"].IsDefined();
  if (has_density && has_mass) where.Fail(entry["mass"], "mass", "give either 'mass' or 'density', not both");
  if (!has_density && !has_mass) where.Fail(entry, "density", "give 'density' (kg/m^3) or 'mass' (kg)");
  if (has_density) spec.density = Positive(where, entry["density"], "density");
  if (has_mass) spec.mass = Positive(where, entry["mass"], "mass");

  if (const YAML::Node f = entry["friction"]) {
    spec.friction = Number(where, f, "friction");
    if (spec.friction < 0.0) where.Fail(f, "friction", "must be >= 0, got " + f.Scalar());
  }
  if (const YAML::Node r = entry["restitution"]) {
    spec.restitution = Number(where, r, "restitution");
    if (spec.restitution < 0.0 || spec.restitution > 1.0) {
      where.Fail(r, "restitution", "must be in [0, 1], got " + r.Scalar());
    }
  }
  if (const YAML::Node c = entry["color"]) {
    const Eigen::Vector3d rgb = Vector3(where, c, "color");
    for (int i = 0; i < 3; ++i) {
      if (rgb[i] < 0.0 || rgb[i] > 255.0 || rgb[i] != std::floor(rgb[i])) {
        where.Fail(c, "color", "components must be integers 0-255");
      }
    }
    spec.color = {static_cast<std::uint8_t>(rgb[0]), static_cast<std::uint8_t>(rgb[1]),
                  static_cast<std::uint8_t>(rgb[2])};
  }

  if (const YAML::Node col = entry["collision"]) {
    if (col.IsScalar()) {
      if (col.Scalar() != "convex_hull") {
        where.Fail(col, "collision", "must be 'convex_hull' or a list of primitives, got '" + col.Scalar() + "'");
      }
      // Empty collision_M: BuildPartType uses the hull of the mesh.
    } else if (col.IsSequence() && col.size() > 0) {
      for (size_t i = 0; i < col.size(); ++i) {
        spec.collision_M.push_back(Primitive(where, col[i], "collision[" + std::to_string(i) + "]", true));
      }
    } else {
      where.Fail(col, "collision", "must be 'convex_hull' or a non-empty list of primitives");
    }
  } else if (primitive) {
    spec.collision_M.push_back(*primitive);  // a primitive part collides as itself
  }

  try {
    return BuildPartType(spec);
  } catch (const std::exception& e) {
    where.Fail(entry, "", e.what());
  }
}

}  // namespace

PartCatalogue PartCatalogue::LoadFile(const std::string& yaml_path) {
  if (!fs::is_regular_file(yaml_path)) throw std::runtime_error(yaml_path + ": part catalogue file does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  const Where top(yaml_path, "catalogue");
  if (!root.IsMap()) top.Fail(root, "", "must be a map with a 'parts' list");
  CheckKeys(top, root, "", {"parts"});
  const YAML::Node list = root["parts"];
  if (!list || !list.IsSequence() || list.size() == 0) top.Fail(root, "parts", "must be a non-empty list");
  PartCatalogue catalogue;
  for (size_t i = 0; i < list.size(); ++i) {
    PartType part = LoadEntry(yaml_path, list[i], static_cast<int>(i));
    if (catalogue.Contains(part.name)) {
      Where(yaml_path, "part '" + part.name + "' (entry " + std::to_string(i) + ")")
          .Fail(list[i]["name"], "name", "duplicate part name");
    }
    catalogue.Add(std::move(part));
  }
  return catalogue;
}

PartCatalogue PartCatalogue::LoadDefault() { return LoadFile(DefaultPartCatalogueFile()); }

const PartType& PartCatalogue::Get(const std::string& name) const {
  const auto it = parts_.find(name);
  if (it == parts_.end()) {
    std::string known;
    for (const auto& kv : parts_) known += (known.empty() ? "" : ", ") + kv.first;
    throw std::out_of_range("part catalogue has no part '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

std::vector<std::string> PartCatalogue::names() const {
  std::vector<std::string> out;
  for (const auto& kv : parts_) out.push_back(kv.first);
  return out;
}

void PartCatalogue::Add(PartType part) {
  part.Validate();
  if (parts_.count(part.name)) {
    throw std::invalid_argument("part catalogue already has a part '" + part.name + "'");
  }
  const std::string name = part.name;
  parts_.emplace(name, std::move(part));
}

std::string DefaultPartCatalogueFile() { return motion::FindModelFile("parts/catalogue.yaml"); }

}  // namespace tracepick::parts
