#include "specquad/msc/msc_geometry.hpp"

#include <cstdio>

namespace specquad::msc {
namespace {

Eigen::Vector3d midpoint(const MeshComplex& c, const Eigen::MatrixXd& V, int e) {
  return 0.5 * (Eigen::Vector3d(V.row(c.topo.E(e, 0))) + Eigen::Vector3d(V.row(c.topo.E(e, 1))));
}

Eigen::Vector3d barycentre(const MeshComplex& c, const Eigen::MatrixXd& V, int f) {
  return (Eigen::Vector3d(V.row(c.F(f, 0))) + Eigen::Vector3d(V.row(c.F(f, 1))) +
          Eigen::Vector3d(V.row(c.F(f, 2)))) /
         3.0;
}

/// The edge shared by faces a and b.
int shared_edge(const MeshComplex& c, int a, int b) {
  for (int k = 0; k < 3; ++k) {
    const int e = c.topo.FE(a, k);
    if (c.other_face(e, a) == b) return e;
  }
  return -1;
}

}  // namespace

NodeGeometry node_geometry(const MeshComplex& c, const Eigen::MatrixXd& V,
                           const MorseSmaleComplex& msc) {
  const auto n = static_cast<Eigen::Index>(msc.nodes.size());
  NodeGeometry g{Eigen::MatrixXd(n, 3), Eigen::VectorXi(n), Eigen::MatrixXd::Zero(n, 3)};
  std::vector<int> face_of_vertex(c.n_vertices(), -1);  // the lowest-numbered face at v
  for (int f = c.n_faces() - 1; f >= 0; --f)
    for (int k = 0; k < 3; ++k) face_of_vertex[c.F(f, k)] = f;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Node& node = msc.nodes[i];
    if (node.type == NodeType::Minimum) {
      const int f = face_of_vertex[node.cell];
      g.position.row(i) = V.row(node.cell);
      g.face(i) = f;
      for (int k = 0; k < 3; ++k) g.bary(i, k) = c.F(f, k) == node.cell ? 1.0 : 0.0;
    } else if (node.type == NodeType::Saddle) {
      const int f = c.topo.EF(node.cell, 0);
      g.position.row(i) = midpoint(c, V, node.cell);
      g.face(i) = f;
      for (int k = 0; k < 3; ++k)
        g.bary(i, k) = (c.F(f, k) == c.topo.E(node.cell, 0) || c.F(f, k) == c.topo.E(node.cell, 1))
                           ? 0.5
                           : 0.0;
    } else {
      g.position.row(i) = barycentre(c, V, node.cell);
      g.face(i) = node.cell;
      g.bary.row(i).setConstant(1.0 / 3.0);
    }
  }
  return g;
}

ArcPolylines arc_polylines(const MeshComplex& c, const Eigen::MatrixXd& V,
                           const MorseSmaleComplex& msc) {
  std::vector<Eigen::Vector3d> pts;
  ArcPolylines out;
  out.offsets.push_back(0);
  for (const Arc& arc : msc.arcs) {
    const int s = msc.nodes[arc.saddle].cell;
    const int nv = c.n_vertices(), ne = c.n_edges();
    pts.push_back(midpoint(c, V, s));
    out.point_ids.push_back(nv + s);
    if (arc.descending) {
      for (int v : arc.cells) {
        pts.emplace_back(V.row(v));
        out.point_ids.push_back(v);
      }
    } else {
      for (std::size_t i = 0; i < arc.cells.size(); ++i) {
        if (i > 0) {
          const int e = shared_edge(c, arc.cells[i - 1], arc.cells[i]);
          pts.push_back(midpoint(c, V, e));
          out.point_ids.push_back(nv + e);
        }
        pts.push_back(barycentre(c, V, arc.cells[i]));
        out.point_ids.push_back(nv + ne + arc.cells[i]);
      }
    }
    out.offsets.push_back(static_cast<std::int64_t>(pts.size()));
  }
  out.points.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) out.points.row(i) = pts[i];
  return out;
}

MscMetrics msc_metrics(const MeshComplex& c, const Eigen::MatrixXd& V,
                       const MorseSmaleComplex& msc) {
  MscMetrics m;
  m.valence.assign(msc.nodes.size(), 0);
  for (const Arc& a : msc.arcs) ++m.valence[a.saddle], ++m.valence[a.extremum];
  for (std::size_t i = 0; i < msc.nodes.size(); ++i) {
    const Node& n = msc.nodes[i];
    const bool on_curve = n.type == NodeType::Minimum  ? c.curve_vertex[n.cell]
                          : n.type == NodeType::Saddle ? c.curve_edge[n.cell]
                                                       : false;
    m.n_minima += n.type == NodeType::Minimum;
    m.n_saddles += n.type == NodeType::Saddle;
    m.n_maxima += n.type == NodeType::Maximum;
    m.n_nodes_on_curves += on_curve;
    if (!on_curve && m.valence[i] != 4) ++m.n_irregular_interior_nodes;
  }
  m.n_arcs = static_cast<int>(msc.arcs.size());
  m.n_cells = static_cast<int>(msc.cells.size());
  for (CellKind k : {CellKind::Quad, CellKind::RepeatedNode, CellKind::Bigon, CellKind::Polygon,
                     CellKind::NoSaddle})
    m.cells_by_kind[cell_kind_name(k)] = 0;
  for (const Cell& cell : msc.cells) ++m.cells_by_kind[cell_kind_name(cell.kind)];
  m.n_quad_cells = m.cells_by_kind["quad"];
  m.euler_characteristic = c.n_vertices() - c.n_edges() + c.n_faces();
  m.euler_msc = static_cast<int>(msc.nodes.size()) - m.n_arcs + m.n_cells;
  // Coverage: curve edges that lie on descending arcs (saddle edges included).
  std::vector<char> covered(c.n_edges(), 0);
  for (const Arc& a : msc.arcs) {
    if (!a.descending) continue;
    covered[msc.nodes[a.saddle].cell] = 1;
    for (std::size_t i = 0; i + 1 < a.cells.size(); ++i) {
      const int e = c.topo.find(a.cells[i], a.cells[i + 1]);
      if (e >= 0) covered[e] = 1;
    }
  }
  double total = 0, on_arcs = 0;
  for (int e = 0; e < c.n_edges(); ++e) {
    if (!c.curve_edge[e]) continue;
    const double len = (V.row(c.topo.E(e, 0)) - V.row(c.topo.E(e, 1))).norm();
    total += len;
    on_arcs += covered[e] ? len : 0.0;
  }
  m.feature_coverage = total > 0 ? on_arcs / total : 1.0;
  int corners = 0, corner_nodes = 0;
  for (int v = 0; v < c.n_vertices(); ++v)
    if (c.corner[v])
      ++corners,
          corner_nodes += msc.vertex_minimum[v] >= 0 && msc.nodes[msc.vertex_minimum[v]].cell == v;
  m.corners_as_nodes = corners ? static_cast<double>(corner_nodes) / corners : 1.0;
  return m;
}

std::string layout_obj(const NodeGeometry& g, const MorseSmaleComplex& msc) {
  std::string out = "# Morse-Smale quad layout (normalised coordinates): nodes and cells\n";
  char buf[128];
  for (Eigen::Index i = 0; i < g.position.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", g.position(i, 0), g.position(i, 1),
                  g.position(i, 2));
    out += buf;
  }
  for (const Cell& cell : msc.cells) {
    if (cell.corners.size() < 3) continue;
    out += "f";
    for (int n : cell.corners) out += " " + std::to_string(n + 1);
    out += "\n";
  }
  return out;
}

}  // namespace specquad::msc
