#pragma once
// The curves of a quad mesh as the exporters group them: per curve id present in curve_edges,
// its edges and vertices; and the corner list without repeats.

#include <string>
#include <vector>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::quadmesh::detail {

/// One curve id's share of curve_edges.
struct CurveGroup {
  int id = 0;  ///< prep curve id
  CurveKind kind = CurveKind::Boundary;
  std::vector<int> edges;     ///< rows of curve_edges, increasing
  std::vector<int> vertices;  ///< vertex ids on those edges, increasing, no repeats
};

/// The groups of every curve id that has at least one curve edge, by increasing id. `mesh` must
/// be valid.
std::vector<CurveGroup> curve_groups(const QuadMesh& mesh);

/// "boundary_<id>" or "feature_<id>".
std::string curve_name(const CurveGroup& group);

/// The corner vertex ids, increasing, without repeats.
std::vector<int> sorted_corners(const QuadMesh& mesh);

}  // namespace specquad::quadmesh::detail
