#pragma once
// A quad(-dominant) mesh as a list of polygons, and the unique edges of such a mesh.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace specquad::report {

/// Faces as vertex-index lists (counter-clockwise), of any size >= 3.
using Polygons = std::vector<std::vector<int>>;

/// The quads of Q (#Q x 4) followed by `others`, as one polygon list.
Polygons all_faces(const Eigen::MatrixXi& Q, const Polygons& others);

/// The unique undirected edges of a polygon mesh, (a < b), sorted, with the number of faces each
/// borders (1 boundary, 2 interior, more non-manifold).
struct EdgeList {
  std::vector<std::array<int, 2>> edges;
  std::vector<int> face_count;
};

/// The edges of `faces` (consecutive vertices of each polygon, last to first).
EdgeList mesh_edges(const Polygons& faces);

}  // namespace specquad::report
