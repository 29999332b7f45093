#include "specquad/report/valence.hpp"

namespace specquad::report {
namespace {

void add(std::vector<int>& histogram, int valence) {
  if (static_cast<int>(histogram.size()) <= valence) histogram.resize(valence + 1, 0);
  ++histogram[valence];
}

bool on_feature(int v, const Eigen::VectorXi& vertex_curve,
                const std::vector<quadmesh::CurveKind>& kind) {
  if (vertex_curve.size() <= v || vertex_curve[v] < 0) return false;
  const auto c = static_cast<std::size_t>(vertex_curve[v]);
  return c < kind.size() && kind[c] == quadmesh::CurveKind::Feature;
}

}  // namespace

ValenceFigures valence_figures(int n_vertices, const EdgeList& edges,
                               const Eigen::VectorXi& corners, const Eigen::VectorXi& vertex_curve,
                               const std::vector<quadmesh::CurveKind>& curve_kind) {
  std::vector<int> valence(n_vertices, 0);
  std::vector<char> boundary(n_vertices, 0), corner(n_vertices, 0);
  ValenceFigures out;
  for (std::size_t e = 0; e < edges.edges.size(); ++e) {
    for (int v : edges.edges[e]) {
      ++valence[v];
      if (edges.face_count[e] == 1) boundary[v] = 1;
    }
    if (edges.face_count[e] > 2) ++out.n_nonmanifold_edges;
  }
  for (Eigen::Index k = 0; k < corners.size(); ++k)
    if (corners[k] >= 0 && corners[k] < n_vertices) corner[corners[k]] = 1;
  for (int v = 0; v < n_vertices; ++v) {
    if (valence[v] == 0) {
      ++out.n_isolated_vertices;
      continue;
    }
    out.n_corner_vertices += corner[v];
    if (boundary[v]) {
      ++out.n_boundary_vertices;
      add(out.histogram_boundary, valence[v]);
      if (!corner[v] && valence[v] != 3) ++out.n_boundary_singularities;
    } else {
      ++out.n_interior_vertices;
      add(out.histogram_interior, valence[v]);
      if (!corner[v] && valence[v] != 4) {
        ++out.n_interior_singularities;
        if (on_feature(v, vertex_curve, curve_kind)) ++out.n_feature_singularities;
      }
    }
  }
  out.n_singularities = out.n_interior_singularities + out.n_boundary_singularities;
  return out;
}

}  // namespace specquad::report
