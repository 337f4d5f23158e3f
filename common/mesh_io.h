#pragma once

#include <string>

#include "tracepick/common/triangle_mesh.h"

namespace tracepick {

/// Triangle mesh files: STL (binary and ASCII) and Wavefront OBJ. Coordinates are written and read
/// as they are (no unit conversion: CAD files are usually in mm, the parts catalogue scales them).
/// Every error is a std::runtime_error naming the file and the line (text formats) or triangle
/// (binary STL) where reading stopped.

/// Reads by extension (.stl / .obj, any case). STL: binary or ASCII, told apart by the binary
/// size rule (84 + 50 n bytes) first, then by the "solid" keyword. Identical STL corners are
/// welded into shared vertices so the result is an indexed mesh.
TriangleMesh ReadMesh(const std::string& path);
TriangleMesh ReadStl(const std::string& path);
/// "v x y z" and "f a b c ..." (1-based or negative indices, "a/t/n" forms; polygons are fanned
/// into triangles). Other statements (vn, vt, o, g, s, usemtl, mtllib, #) are ignored.
TriangleMesh ReadObj(const std::string& path);

/// Writes by extension: .stl as binary STL, .obj as OBJ.
void WriteMesh(const TriangleMesh& mesh, const std::string& path);
/// Binary STL stores float32: coordinates round to ~7 significant digits.
void WriteStlBinary(const TriangleMesh& mesh, const std::string& path);
void WriteStlAscii(const TriangleMesh& mesh, const std::string& path, const std::string& solid_name = "mesh");
/// Full double precision (%.17g).
void WriteObj(const TriangleMesh& mesh, const std::string& path);

}  // namespace tracepick
