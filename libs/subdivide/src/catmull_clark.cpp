#include "specquad/subdivide/catmull_clark.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "specquad/core/errors.hpp"

namespace specquad::subdivide {
namespace {

/// Unique edges of the quads, with their faces and curve ids.
struct Edges {
  std::vector<std::array<int, 2>> ends;
  std::vector<std::array<int, 2>> faces;  ///< second -1 on the boundary
  std::vector<int> curve;                 ///< curve id, -1 if not a curve edge
  std::vector<int> face_edge;             ///< 4 #Q: edge of side k (corner k to k+1)
};

Edges quad_edges(const quadmesh::QuadMesh& m) {
  struct Half {
    int a, b, face, side;
  };
  std::vector<Half> halves;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      const int a = m.Q(q, k), b = m.Q(q, (k + 1) % 4);
      halves.push_back({std::min(a, b), std::max(a, b), static_cast<int>(q), k});
    }
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return std::tie(x.a, x.b, x.face) < std::tie(y.a, y.b, y.face);
  });
  Edges e;
  e.face_edge.assign(4 * m.Q.rows(), -1);
  for (std::size_t i = 0; i < halves.size();) {
    std::size_t j = i;
    while (j < halves.size() && halves[j].a == halves[i].a && halves[j].b == halves[i].b) ++j;
    if (j - i > 2)
      throw InvalidInput("subdivide: edge (" + std::to_string(halves[i].a) + ", " +
                         std::to_string(halves[i].b) + ") has more than two quads");
    const int id = static_cast<int>(e.ends.size());
    e.ends.push_back({halves[i].a, halves[i].b});
    e.faces.push_back({halves[i].face, j - i == 2 ? halves[i + 1].face : -1});
    e.curve.push_back(-1);
    for (std::size_t k = i; k < j; ++k) e.face_edge[4 * halves[k].face + halves[k].side] = id;
    i = j;
  }
  for (Eigen::Index c = 0; c < m.curve_edges.rows(); ++c) {
    const int a = std::min(m.curve_edges(c, 0), m.curve_edges(c, 1));
    const int b = std::max(m.curve_edges(c, 0), m.curve_edges(c, 1));
    const auto it = std::lower_bound(e.ends.begin(), e.ends.end(), std::array<int, 2>{a, b});
    if (it != e.ends.end() && (*it)[0] == a && (*it)[1] == b)
      e.curve[it - e.ends.begin()] = m.curve_edge_curve(c);
  }
  return e;
}

bool is_crease(const Edges& e, int i) {
  return e.curve[i] >= 0 || e.faces[i][1] < 0;
}

/// The new position of old vertex v.
Eigen::Vector3d vertex_point(const quadmesh::QuadMesh& m, const Edges& e, int v,
                             const std::vector<std::vector<int>>& vertex_edges,
                             const std::vector<std::vector<int>>& vertex_faces,
                             const Eigen::MatrixXd& face_point, const std::vector<char>& corner) {
  const Eigen::Vector3d P = m.V.row(v);
  std::vector<int> creases;
  for (int i : vertex_edges[v])
    if (is_crease(e, i)) creases.push_back(i);
  if (corner[v] || creases.size() >= 3 || vertex_faces[v].empty()) return P;
  auto other = [&](int i) -> Eigen::Vector3d {
    return m.V.row(e.ends[i][0] == v ? e.ends[i][1] : e.ends[i][0]);
  };
  if (creases.size() == 2) return (other(creases[0]) + 6.0 * P + other(creases[1])) / 8.0;
  const double n = static_cast<double>(vertex_edges[v].size());
  Eigen::Vector3d Q = Eigen::Vector3d::Zero(), R = Eigen::Vector3d::Zero();
  for (int f : vertex_faces[v]) Q += face_point.row(f).transpose();
  Q /= static_cast<double>(vertex_faces[v].size());
  for (int i : vertex_edges[v]) R += 0.5 * (P + other(i));
  R /= n;
  return (Q + 2.0 * R + (n - 3.0) * P) / n;
}

}  // namespace

quadmesh::QuadMesh catmull_clark(const quadmesh::QuadMesh& m) {
  quadmesh::validate(m);
  const Edges e = quad_edges(m);
  const auto nv = static_cast<int>(m.V.rows()), ne = static_cast<int>(e.ends.size());
  const auto nq = static_cast<int>(m.Q.rows());
  Eigen::MatrixXd face_point(nq, 3);
  for (int q = 0; q < nq; ++q)
    face_point.row(q) =
        0.25 * (m.V.row(m.Q(q, 0)) + m.V.row(m.Q(q, 1)) + m.V.row(m.Q(q, 2)) + m.V.row(m.Q(q, 3)));
  std::vector<std::vector<int>> vertex_edges(nv), vertex_faces(nv);
  for (int i = 0; i < ne; ++i)
    for (int v : e.ends[i]) vertex_edges[v].push_back(i);
  for (int q = 0; q < nq; ++q)
    for (int k = 0; k < 4; ++k) vertex_faces[m.Q(q, k)].push_back(q);
  std::vector<char> corner(nv, 0);
  for (int c : m.corners) corner[c] = 1;

  quadmesh::QuadMesh out;
  out.V.resize(nv + ne + nq, 3);
  out.vertex_curve = Eigen::VectorXi::Constant(nv + ne + nq, -1);
  out.vertex_curve.head(nv) = m.vertex_curve;
  for (int v = 0; v < nv; ++v)
    out.V.row(v) = vertex_point(m, e, v, vertex_edges, vertex_faces, face_point, corner);
  std::vector<std::array<int, 3>> curve_edges;
  for (int i = 0; i < ne; ++i) {
    const Eigen::Vector3d a = m.V.row(e.ends[i][0]), b = m.V.row(e.ends[i][1]);
    Eigen::Vector3d p = 0.5 * (a + b);
    if (!is_crease(e, i))
      p = 0.5 * p +
          0.25 * (face_point.row(e.faces[i][0]) + face_point.row(e.faces[i][1])).transpose();
    out.V.row(nv + i) = p;
    if (e.curve[i] >= 0) {
      out.vertex_curve(nv + i) = e.curve[i];
      curve_edges.push_back({e.ends[i][0], nv + i, e.curve[i]});
      curve_edges.push_back({nv + i, e.ends[i][1], e.curve[i]});
    }
  }
  out.V.bottomRows(nq) = face_point;
  out.Q.resize(4 * nq, 4);
  for (int q = 0; q < nq; ++q)
    for (int k = 0; k < 4; ++k)
      out.Q.row(4 * q + k) << m.Q(q, k), nv + e.face_edge[4 * q + k], nv + ne + q,
          nv + e.face_edge[4 * q + (k + 3) % 4];
  out.curve_edges.resize(static_cast<Eigen::Index>(curve_edges.size()), 2);
  out.curve_edge_curve.resize(static_cast<Eigen::Index>(curve_edges.size()));
  for (std::size_t i = 0; i < curve_edges.size(); ++i) {
    out.curve_edges.row(i) << curve_edges[i][0], curve_edges[i][1];
    out.curve_edge_curve(i) = curve_edges[i][2];
  }
  out.curve_kind = m.curve_kind;
  out.corners = m.corners;
  return out;
}

double project_onto_input(const ProjectionTarget& t, quadmesh::QuadMesh& m) {
  std::vector<char> corner(m.V.rows(), 0);
  for (int c : m.corners) corner[c] = 1;
  const Eigen::MatrixXd& SV = t.surface->V();
  double moved = 0.0;
  int hint = -1;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    if (corner[v]) continue;
    const Eigen::Vector3d p = m.V.row(v);
    Eigen::Vector3d best = p;
    if (m.vertex_curve(v) >= 0) {
      double best_d = std::numeric_limits<double>::infinity();
      for (Eigen::Index c = 0; c < t.curve_edges.rows(); ++c) {
        if (t.curve_edge_curve(c) != m.vertex_curve(v)) continue;
        const Eigen::Vector3d a = SV.row(t.curve_edges(c, 0)), b = SV.row(t.curve_edges(c, 1));
        const double len2 = (b - a).squaredNorm();
        const double s = len2 > 0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
        const Eigen::Vector3d q = a + s * (b - a);
        if ((q - p).squaredNorm() < best_d) best_d = (q - p).squaredNorm(), best = q;
      }
    } else {
      const spatial::SurfaceHit hit = t.surface->closest(p, hint);
      hint = hit.face;
      best = hit.point;
    }
    moved = std::max(moved, (best - p).norm());
    m.V.row(v) = best.transpose();
  }
  return moved;
}

}  // namespace specquad::subdivide
