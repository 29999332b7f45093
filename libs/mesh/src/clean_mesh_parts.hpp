#pragma once
// Private pieces of clean_mesh: triangulation of polygons, manifold and orientation checks, and the
// welding of coincident vertices. Vertex indices are the input file's throughout; a face index is
// a position in the triangle list being checked.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace specquad::mesh::detail {

using Triangle = std::array<int, 3>;

/// Triangles and, for each, the input polygon it came from.
struct Triangles {
  std::vector<Triangle> tri;
  std::vector<int> source;
};

/// Triangulates a polygon (its corner positions, in order) by ear clipping in its best-fit plane,
/// preferring the best-shaped valid ear, so non-convex planar polygons give valid triangles.
/// Returns #corners - 2 triples of corner positions (0-based), with the polygon's orientation.
/// Degenerate polygons (zero Newell normal) and polygons with more than 500 corners get a fan from
/// corner 0 instead.
std::vector<Triangle> triangulate_polygon(const std::vector<Eigen::Vector3d>& corners);

/// An edge (a < b) with more than two incident faces.
struct NonManifoldEdge {
  int a = 0, b = 0;
  std::vector<int> faces;
};

/// A vertex whose incident faces form `fans` > 1 separate edge-connected fans.
struct NonManifoldVertex {
  int vertex = 0;
  int fans = 0;
};

/// Every non-manifold edge and vertex of `tris`, each list sorted by vertex index. Fans are only
/// joined across manifold edges (two faces).
struct ManifoldDefects {
  std::vector<NonManifoldEdge> edges;
  std::vector<NonManifoldVertex> vertices;
  bool empty() const { return edges.empty() && vertices.empty(); }
};
ManifoldDefects find_manifold_defects(const std::vector<Triangle>& tris, int n_vertices);

/// Two faces that traverse the edge from `from` to `to` in the same direction.
struct OrientationConflict {
  int from = 0, to = 0;
  int face_a = 0, face_b = 0;
};
/// The first such pair (in edge order), if any. Requires manifold edges.
std::optional<OrientationConflict> find_orientation_conflict(const std::vector<Triangle>& tris);

/// Consistent orientation per edge-connected component: `flip[f]` says whether face f must be
/// reversed. Each component keeps the orientation of the majority of its faces (ties: that of its
/// lowest face). If a component is not orientable, `orientable` is false and `stuck_face` is a
/// face where the propagation met itself reversed. Requires manifold edges.
struct Orientation {
  std::vector<char> flip;
  std::int64_t flipped = 0;
  bool orientable = true;
  int stuck_face = -1;
};
Orientation orient_consistently(const std::vector<Triangle>& tris);

/// Result of welding exactly coincident vertices (repair only).
struct Weld {
  std::vector<int> representative;    ///< per input vertex: itself, or the lowest coincident one
  Triangles faces;                    ///< after merging, without degenerate and duplicate faces
  std::int64_t degenerate_faces = 0;  ///< faces that lost a vertex to the merge
  std::int64_t duplicate_faces = 0;   ///< faces with the same vertex set as an earlier one
  std::vector<std::string> warnings;  ///< coincident vertices left apart, and why
};

/// Merges every group of exactly coincident referenced vertices into its lowest index, drops the
/// faces this makes degenerate and all duplicate faces, except that a group whose merge would
/// create a non-manifold edge or vertex is left apart (with a warning).
Weld weld_coincident_vertices(const std::vector<Eigen::Vector3d>& points, const Triangles& faces);

/// Drops faces with a repeated vertex and faces whose vertex set repeats an earlier face's.
void drop_degenerate_and_duplicates(Triangles& faces, std::int64_t& degenerate,
                                    std::int64_t& duplicates);

}  // namespace specquad::mesh::detail
