#include "tracepick/common/mesh_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace tracepick {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return Lower(path.substr(dot));
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open mesh file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Welds identical corners: STL lists every triangle's corners separately.
class VertexWelder {
 public:
  explicit VertexWelder(TriangleMesh* mesh) : mesh_(mesh) {}
  int Index(const Eigen::Vector3d& v) {
    const auto key = std::make_tuple(v.x(), v.y(), v.z());
    const auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const int i = static_cast<int>(mesh_->vertices.size());
    mesh_->vertices.push_back(v);
    index_.emplace(key, i);
    return i;
  }

 private:
  TriangleMesh* mesh_;
  std::map<std::tuple<double, double, double>, int> index_;
};

void CheckFinite(const Eigen::Vector3d& v, const std::string& where) {
  if (!v.allFinite()) throw std::runtime_error(where + ": coordinate is not finite");
}

TriangleMesh ParseBinaryStl(const std::string& path, const std::string& data) {
  std::uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  TriangleMesh mesh;
  VertexWelder welder(&mesh);
  mesh.triangles.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* p = data.data() + 84 + 50 * static_cast<size_t>(t) + 12;  // skip the facet normal
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, p + 12 * k, 12);
      const Eigen::Vector3d v(xyz[0], xyz[1], xyz[2]);
      CheckFinite(v, path + ": triangle " + std::to_string(t));
      tri[k] = welder.Index(v);
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

TriangleMesh ParseAsciiStl(const std::string& path, const std::string& data) {
  TriangleMesh mesh;
  VertexWelder welder(&mesh);
  std::istringstream in(data);
  std::string line;
  int line_number = 0;
  std::vector<int> corners;
  bool in_facet = false, saw_end = false;
  auto where = [&] { return path + ": line " + std::to_string(line_number); };
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    word = Lower(word);
    if (word == "solid" || word == "outer" || word == "endloop") {
      continue;
    } else if (word == "facet") {
      if (in_facet) throw std::runtime_error(where() + ": 'facet' before 'endfacet'");
      in_facet = true;
      corners.clear();
    } else if (word == "vertex") {
      if (!in_facet) throw std::runtime_error(where() + ": 'vertex' outside a facet");
      Eigen::Vector3d v;
      if (!(words >> v.x() >> v.y() >> v.z())) {
        throw std::runtime_error(where() + ": 'vertex' needs three numbers, got '" + line + "'");
      }
      CheckFinite(v, where());
      corners.push_back(welder.Index(v));
    } else if (word == "endfacet") {
      if (!in_facet) throw std::runtime_error(where() + ": 'endfacet' without 'facet'");
      if (corners.size() != 3) {
        throw std::runtime_error(where() + ": facet has " + std::to_string(corners.size()) +
                                 " vertices, STL facets have 3");
      }
      mesh.triangles.emplace_back(corners[0], corners[1], corners[2]);
      in_facet = false;
    } else if (word == "endsolid") {
      saw_end = true;
      break;
    } else {
      throw std::runtime_error(where() + ": unexpected '" + word + "' in ASCII STL");
    }
  }
  if (in_facet) throw std::runtime_error(where() + ": file ends inside a facet (truncated?)");
  if (!saw_end) throw std::runtime_error(where() + ": no 'endsolid' (truncated ASCII STL?)");
  if (mesh.triangles.empty()) throw std::runtime_error(path + ": STL has no triangles");
  return mesh;
}

std::ofstream OpenForWriting(const std::string& path, std::ios::openmode mode = std::ios::out) {
  std::ofstream out(path, mode);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  return out;
}

void CheckWritable(const TriangleMesh& mesh, const std::string& path) {
  try {
    mesh.Validate(path);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("cannot write ") + e.what());
  }
}

Eigen::Vector3d FacetNormal(const TriangleMesh& mesh, const Eigen::Vector3i& t) {
  const Eigen::Vector3d n =
      (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

}  // namespace

TriangleMesh ReadStl(const std::string& path) {
  const std::string data = ReadWholeFile(path);
  if (data.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() == 84 + 50 * static_cast<std::uint64_t>(count)) {
      if (count == 0) throw std::runtime_error(path + ": binary STL has no triangles");
      return ParseBinaryStl(path, data);
    }
  }
  // Not a consistent binary file: ASCII when it starts with "solid", else a broken binary file.
  size_t first = data.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && Lower(data.substr(first, 5)) == "solid") {
    // A binary file may also start with "solid": ASCII STL is text, so reject NUL bytes early.
    if (data.find('\0') == std::string::npos) return ParseAsciiStl(path, data);
  }
  if (data.size() < 84) {
    throw std::runtime_error(path + ": " + std::to_string(data.size()) +
                             " bytes is too short for a binary STL (84-byte header) and it is not ASCII STL");
  }
  std::uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  const std::uint64_t expected = 84 + 50 * static_cast<std::uint64_t>(count);
  const std::uint64_t complete = data.size() < 84 ? 0 : (data.size() - 84) / 50;
  throw std::runtime_error(path + ": binary STL header says " + std::to_string(count) + " triangles (" +
                           std::to_string(expected) + " bytes) but the file has " + std::to_string(data.size()) +
                           " bytes: truncated or corrupt at triangle " + std::to_string(complete));
}

TriangleMesh ReadObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open mesh file");
  TriangleMesh mesh;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    auto where = [&] { return path + ": line " + std::to_string(line_number); };
    std::istringstream words(line);
    std::string word;
    if (!(words >> word) || word[0] == '#') continue;
    if (word == "v") {
      Eigen::Vector3d v;
      if (!(words >> v.x() >> v.y() >> v.z())) {
        throw std::runtime_error(where() + ": 'v' needs three numbers, got '" + line + "'");
      }
      CheckFinite(v, where());
      mesh.vertices.push_back(v);
    } else if (word == "f") {
      std::vector<int> face;
      std::string corner;
      while (words >> corner) {
        const std::string index_text = corner.substr(0, corner.find('/'));
        size_t used = 0;
        long index = 0;
        try {
          index = std::stol(index_text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != index_text.size()) {
          throw std::runtime_error(where() + ": face corner '" + corner + "' is not a vertex index");
        }
        const long n = static_cast<long>(mesh.vertices.size());
        const long resolved = index > 0 ? index - 1 : n + index;  // negative: relative to the end
        if (index == 0 || resolved < 0 || resolved >= n) {
          throw std::runtime_error(where() + ": face index " + std::to_string(index) + " is out of range (" +
                                   std::to_string(n) + " vertices defined so far)");
        }
        face.push_back(static_cast<int>(resolved));
      }
      if (face.size() < 3) {
        throw std::runtime_error(where() + ": face has " + std::to_string(face.size()) + " corners, needs >= 3");
      }
      for (size_t k = 1; k + 1 < face.size(); ++k) mesh.triangles.emplace_back(face[0], face[k], face[k + 1]);
    }
    // vn, vt, o, g, s, usemtl, mtllib, l, p: not needed for a solid's shape.
  }
  if (mesh.triangles.empty()) throw std::runtime_error(path + ": OBJ has no faces");
  return mesh;
}

TriangleMesh ReadMesh(const std::string& path) {
  const std::string ext = Extension(path);
  if (ext == ".stl") return ReadStl(path);
  if (ext == ".obj") return ReadObj(path);
  throw std::runtime_error(path + ": unknown mesh format '" + ext + "' (expected .stl or .obj)");
}

void WriteStlBinary(const TriangleMesh& mesh, const std::string& path) {
  CheckWritable(mesh, path);
  std::ofstream out = OpenForWriting(path, std::ios::out | std::ios::binary);
  std::array<char, 80> header{};
  std::snprintf(header.data(), header.size(), "tracepick binary STL");
  out.write(header.data(), header.size());
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : mesh.triangles) {
    float record[12];
    const Eigen::Vector3d n = FacetNormal(mesh, t);
    for (int i = 0; i < 3; ++i) record[i] = static_cast<float>(n[i]);
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 3; ++i) record[3 + 3 * k + i] = static_cast<float>(mesh.vertices[t[k]][i]);
    }
    out.write(reinterpret_cast<const char*>(record), sizeof(record));
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

void WriteStlAscii(const TriangleMesh& mesh, const std::string& path, const std::string& solid_name) {
  CheckWritable(mesh, path);
  std::ofstream out = OpenForWriting(path);
  char buffer[256];
  out << "solid " << solid_name << "\n";
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = FacetNormal(mesh, t);
    std::snprintf(buffer, sizeof(buffer), "  facet normal %.9g %.9g %.9g\n    outer loop\n", n.x(), n.y(), n.z());
    out << buffer;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = mesh.vertices[t[k]];
      std::snprintf(buffer, sizeof(buffer), "      vertex %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
      out << buffer;
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << solid_name << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

void WriteObj(const TriangleMesh& mesh, const std::string& path) {
  CheckWritable(mesh, path);
  std::ofstream out = OpenForWriting(path);
  char buffer[160];
  out << "# tracepick OBJ: " << mesh.vertices.size() << " vertices, " << mesh.triangles.size() << " triangles\n";
  for (const auto& v : mesh.vertices) {
    std::snprintf(buffer, sizeof(buffer), "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    out << buffer;
  }
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) throw std::runtime_error(path + ": write failed");
}

void WriteMesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = Extension(path);
  if (ext == ".stl") return WriteStlBinary(mesh, path);
  if (ext == ".obj") return WriteObj(mesh, path);
  throw std::runtime_error(path + ": unknown mesh format '" + ext + "' (expected .stl or .obj)");
}

}  // namespace tracepick
