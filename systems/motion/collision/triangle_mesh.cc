#include "tracepick/systems/motion/collision/triangle_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tracepick::motion {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("mesh file '" + path + "': " + what);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot be opened (missing or unreadable)");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Binary STL: 80-byte header, uint32 count, then 50 bytes per triangle (normal, 3 vertices as
// float32, uint16 attribute). An exact size match tells it from ASCII, whose files may also
// start with "solid".
bool LooksLikeBinaryStl(const std::string& data) {
  if (data.size() < 84) return false;
  uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  return data.size() == 84 + 50ull * count;
}

void ReadBinaryStl(const std::string& data, std::vector<Eigen::Vector3d>* vertices,
                   std::vector<Eigen::Vector3i>* triangles) {
  uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  for (uint32_t t = 0; t < count; ++t) {
    const char* record = data.data() + 84 + 50ull * t + 12;  // skip the normal
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, record + 12 * k, 12);
      tri[k] = static_cast<int>(vertices->size());
      vertices->emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    triangles->push_back(tri);
  }
}

void ReadAsciiStl(const std::string& path, const std::string& data, std::vector<Eigen::Vector3d>* vertices,
                  std::vector<Eigen::Vector3i>* triangles) {
  std::istringstream in(data);
  std::string word;
  int in_facet = 0;
  while (in >> word) {
    if (Lower(word) != "vertex") continue;
    Eigen::Vector3d v;
    if (!(in >> v.x() >> v.y() >> v.z())) Fail(path, "malformed ASCII STL vertex");
    vertices->push_back(v);
    if (++in_facet == 3) {
      const int n = static_cast<int>(vertices->size());
      triangles->emplace_back(n - 3, n - 2, n - 1);
      in_facet = 0;
    }
  }
  if (in_facet != 0) Fail(path, "ASCII STL ends inside a facet");
}

// An OBJ face index: 1-based, negative from the end; "v/vt/vn" keeps the v part.
int ObjIndex(const std::string& path, const std::string& token, int num_vertices, int line) {
  const std::string v = token.substr(0, token.find('/'));
  int index = 0;
  try {
    size_t used = 0;
    index = std::stoi(v, &used);
    if (used != v.size()) throw std::invalid_argument(v);
  } catch (const std::exception&) {
    Fail(path, "line " + std::to_string(line) + ": bad face index '" + token + "'");
  }
  const int zero_based = index > 0 ? index - 1 : num_vertices + index;
  if (index == 0 || zero_based < 0 || zero_based >= num_vertices) {
    Fail(path, "line " + std::to_string(line) + ": face index " + std::to_string(index) + " is out of range (" +
                   std::to_string(num_vertices) + " vertices so far)");
  }
  return zero_based;
}

void ReadObj(const std::string& path, const std::string& data, std::vector<Eigen::Vector3d>* vertices,
             std::vector<Eigen::Vector3i>* triangles) {
  std::istringstream in(data);
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::istringstream fields(text);
    std::string tag;
    if (!(fields >> tag)) continue;
    if (tag == "v") {
      Eigen::Vector3d v;
      if (!(fields >> v.x() >> v.y() >> v.z())) Fail(path, "line " + std::to_string(line) + ": malformed vertex");
      vertices->push_back(v);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string token;
      const int n = static_cast<int>(vertices->size());
      while (fields >> token) face.push_back(ObjIndex(path, token, n, line));
      if (face.size() < 3) Fail(path, "line " + std::to_string(line) + ": a face needs at least 3 vertices");
      for (size_t k = 1; k + 1 < face.size(); ++k) triangles->emplace_back(face[0], face[k], face[k + 1]);
    }
  }
}

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles,
                           const std::string& source)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) throw std::logic_error("mesh " + source + " has no triangles");
  for (size_t i = 0; i < vertices_.size(); ++i) {
    if (!vertices_[i].allFinite()) throw std::logic_error("mesh " + source + ": vertex " + std::to_string(i) + " is not finite");
  }
  const int n = static_cast<int>(vertices_.size());
  for (size_t t = 0; t < triangles_.size(); ++t) {
    if (triangles_[t].minCoeff() < 0 || triangles_[t].maxCoeff() >= n) {
      throw std::logic_error("mesh " + source + ": triangle " + std::to_string(t) + " has a vertex index out of range (" +
                             std::to_string(n) + " vertices)");
    }
  }
}

TriangleMesh TriangleMesh::FromFile(const std::string& path, const Eigen::Vector3d& scale) {
  if (path.rfind("package://", 0) == 0) {
    Fail(path, "package:// URIs are not resolved (no ROS package path here); give a file path");
  }
  if (!scale.allFinite() || (scale.array() <= 0.0).any()) {
    std::ostringstream s;
    s << scale.transpose();
    Fail(path, "scale must be positive and finite, got " + s.str());
  }
  const std::string lower = Lower(path);
  const bool stl = EndsWith(lower, ".stl");
  const bool obj = EndsWith(lower, ".obj");
  if (!stl && !obj) Fail(path, "unsupported format (supported: .stl, .obj)");
  const std::string data = ReadAll(path);

  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  if (obj) {
    ReadObj(path, data, &vertices, &triangles);
  } else if (LooksLikeBinaryStl(data)) {
    ReadBinaryStl(data, &vertices, &triangles);
  } else {
    ReadAsciiStl(path, data, &vertices, &triangles);
  }
  if (triangles.empty()) Fail(path, "contains no triangles");
  for (Eigen::Vector3d& v : vertices) {
    v = v.cwiseProduct(scale);
    if (!v.allFinite()) Fail(path, "has a vertex that is not finite");
  }
  return TriangleMesh(std::move(vertices), std::move(triangles), "'" + path + "'");
}

}  // namespace tracepick::motion
