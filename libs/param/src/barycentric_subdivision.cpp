#include "specquad/param/barycentric_subdivision.hpp"

namespace specquad::param {
namespace {

int small(int t, int k, int j) {
  return 6 * t + 2 * k + j;
}

int slot_of(const mesh::EdgeTopology& topo, int t, int e) {
  for (int k = 0; k < 3; ++k)
    if (topo.FE(t, k) == e) return k;
  return -1;
}

/// Twins of the three edges of small triangle (t, k, j); see the header for the corner order.
void set_twins(const mesh::EdgeTopology& topo, int t, int k, int j, BarycentricSubdivision& bs) {
  const int s = small(t, k, j), e = topo.FE(t, k);
  const int u = topo.EF(e, 0) == t ? topo.EF(e, 1) : topo.EF(e, 0);
  // Edge 0 runs along the mesh edge; across it lies the other face's small triangle at the same
  // mesh vertex, which traverses the edge the other way (its j is 1 - j).
  if (u >= 0) {
    bs.twin_triangle(s, 0) = small(u, slot_of(topo, u, e), 1 - j);
    bs.twin_edge(s, 0) = 0;
  }
  if (j == 0) {  // (p, m, b): (m, b) faces (m, q, b)'s (b, m); (b, p) faces slot k-1's (p, b)
    bs.twin_triangle(s, 1) = small(t, k, 1), bs.twin_edge(s, 1) = 2;
    bs.twin_triangle(s, 2) = small(t, (k + 2) % 3, 1), bs.twin_edge(s, 2) = 1;
  } else {  // (m, q, b): (q, b) faces slot k+1's (b, q); (b, m) faces (p, m, b)'s (m, b)
    bs.twin_triangle(s, 1) = small(t, (k + 1) % 3, 0), bs.twin_edge(s, 1) = 2;
    bs.twin_triangle(s, 2) = small(t, k, 0), bs.twin_edge(s, 2) = 1;
  }
}

}  // namespace

BarycentricSubdivision barycentric_subdivision(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                               const mesh::EdgeTopology& topo) {
  BarycentricSubdivision bs;
  bs.n_vertices = static_cast<int>(V.rows());
  bs.n_edges = static_cast<int>(topo.E.rows());
  bs.n_faces = static_cast<int>(F.rows());
  bs.F = F;
  bs.X.resize(bs.n_vertices + bs.n_edges + bs.n_faces, 3);
  bs.X.topRows(bs.n_vertices) = V;
  for (int e = 0; e < bs.n_edges; ++e)
    bs.X.row(bs.edge_vertex(e)) = 0.5 * (V.row(topo.E(e, 0)) + V.row(topo.E(e, 1)));
  for (int t = 0; t < bs.n_faces; ++t)
    bs.X.row(bs.face_vertex(t)) = (V.row(F(t, 0)) + V.row(F(t, 1)) + V.row(F(t, 2))) / 3.0;
  bs.T.resize(6 * bs.n_faces, 3);
  bs.twin_triangle = Eigen::MatrixXi::Constant(6 * bs.n_faces, 3, -1);
  bs.twin_edge = Eigen::MatrixXi::Constant(6 * bs.n_faces, 3, -1);
  bs.mesh_edge.resize(6 * bs.n_faces);
  for (int t = 0; t < bs.n_faces; ++t)
    for (int k = 0; k < 3; ++k) {
      const int p = F(t, k), q = F(t, (k + 1) % 3);
      const int m = bs.edge_vertex(topo.FE(t, k)), b = bs.face_vertex(t);
      bs.T.row(small(t, k, 0)) << p, m, b;
      bs.T.row(small(t, k, 1)) << m, q, b;
      bs.mesh_edge(small(t, k, 0)) = bs.mesh_edge(small(t, k, 1)) = topo.FE(t, k);
      set_twins(topo, t, k, 0, bs);
      set_twins(topo, t, k, 1, bs);
    }
  return bs;
}

Eigen::Vector3d BarycentricSubdivision::face_coordinates(int s, const Eigen::Vector3d& w) const {
  const int k = (s % 6) / 2, j = s % 2;
  Eigen::Vector3d corner[3];
  const Eigen::Vector3d third = Eigen::Vector3d::Constant(1.0 / 3.0);
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), q = p;
  p(k) = 1.0;
  q((k + 1) % 3) = 1.0;
  const Eigen::Vector3d m = 0.5 * (p + q);
  if (j == 0) {
    corner[0] = p, corner[1] = m, corner[2] = third;
  } else {
    corner[0] = m, corner[1] = q, corner[2] = third;
  }
  return w(0) * corner[0] + w(1) * corner[1] + w(2) * corner[2];
}

PointCorners point_corners(const BarycentricSubdivision& bs) {
  PointCorners pc{std::vector<int>(bs.n_points() + 1, 0), {}};
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3; ++i) ++pc.offsets[bs.T(s, i) + 1];
  for (int x = 0; x < bs.n_points(); ++x) pc.offsets[x + 1] += pc.offsets[x];
  pc.corners.resize(pc.offsets.back());
  std::vector<int> fill(pc.offsets.begin(), pc.offsets.end() - 1);
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3; ++i) pc.corners[fill[bs.T(s, i)]++] = 3 * s + i;
  return pc;
}

}  // namespace specquad::param
