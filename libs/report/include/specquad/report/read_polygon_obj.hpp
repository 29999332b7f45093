#pragma once
// A small reader of polygon OBJ files (v and f records; faces of any size) for foreign
// quad(-dominant) meshes such as a QuadriFlow result.

#include <filesystem>

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/report/polygon_mesh.hpp"

namespace specquad::report {

/// A mesh read from an OBJ: its quads as a QuadMesh (no curves, no corners, vertex_curve all -1)
/// and its other faces.
struct PolygonObj {
  quadmesh::QuadMesh quads;
  Polygons non_quads;
};

/// Reads `file`: `v x y z` (extra components ignored), `f a b c ...` with 1-based or negative
/// (relative) indices, optionally a/b/c forms (only the vertex index is used); other records
/// (vt, vn, o, g, s, usemtl, mtllib, #) are skipped. Throws InvalidInput with "file:line: what"
/// for a malformed number, a non-finite coordinate, an index out of range, a face with fewer than
/// 3 or repeated vertices, or a file without faces.
PolygonObj read_polygon_obj(const std::filesystem::path& file);

}  // namespace specquad::report
