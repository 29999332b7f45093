#include <string>

#include "specquad/core/errors.hpp"
#include "specquad/msc/discrete_gradient.hpp"

namespace specquad::msc {

MeshComplex mesh_complex(const Eigen::MatrixXi& F, int n_vertices,
                         const Eigen::MatrixXi& curve_edges, const std::vector<int>& corners,
                         const std::vector<int>& curve_ids) {
  MeshComplex c;
  c.F = F;
  c.topo = mesh::edge_topology(F, n_vertices);
  c.curve_edge.assign(static_cast<std::size_t>(c.topo.E.rows()), 0);
  c.curve_vertex.assign(static_cast<std::size_t>(n_vertices), 0);
  c.corner.assign(static_cast<std::size_t>(n_vertices), 0);
  c.edge_curve.assign(static_cast<std::size_t>(c.topo.E.rows()), -1);
  for (Eigen::Index k = 0; k < curve_edges.rows(); ++k) {
    const int e = c.topo.find(curve_edges(k, 0), curve_edges(k, 1));
    if (e < 0)
      throw InvalidInput("curve edge (" + std::to_string(curve_edges(k, 0)) + ", " +
                         std::to_string(curve_edges(k, 1)) + ") is not an edge of the mesh");
    c.curve_edge[e] = 1;
    if (static_cast<std::size_t>(k) < curve_ids.size()) c.edge_curve[e] = curve_ids[k];
    c.curve_vertex[curve_edges(k, 0)] = c.curve_vertex[curve_edges(k, 1)] = 1;
  }
  // Boundary edges are always curves (prep-features makes them so; be safe for other inputs).
  for (int e = 0; e < c.n_edges(); ++e)
    if (c.topo.is_boundary(e)) {
      c.curve_edge[e] = 1;
      c.curve_vertex[c.topo.E(e, 0)] = c.curve_vertex[c.topo.E(e, 1)] = 1;
    }
  // A corner where a feature curve ends inside the surface (one curve edge) is not forced to be
  // a minimum: a forced minimum there has only the curve's last arc, and the cell around it would
  // meet itself across that arc (docs/DESIGN.md, "Curve ends"). It stays a curve vertex.
  std::vector<int> curve_valence(static_cast<std::size_t>(n_vertices), 0);
  for (int e = 0; e < c.n_edges(); ++e)
    if (c.curve_edge[e]) ++curve_valence[c.topo.E(e, 0)], ++curve_valence[c.topo.E(e, 1)];
  for (int v : corners) {
    c.curve_vertex[v] = 1;
    if (curve_valence[v] == 1)
      ++c.n_free_curve_ends;
    else
      c.corner[v] = 1;
  }
  return c;
}

}  // namespace specquad::msc
