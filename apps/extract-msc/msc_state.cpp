#include "msc_state.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace specquad::msc {
namespace {

std::vector<int> to_vector(const store::NpyArray& a) {
  const Eigen::VectorXi v = store::npy_to_matrix<std::int32_t>(a).reshaped();
  return {v.data(), v.data() + v.size()};
}

void write_nodes(const MscInput& in, const MorseSmaleComplex& msc, const MscMetrics& m,
                 store::StateWriter& state) {
  const NodeGeometry g = node_geometry(in.complex, in.V, msc);
  std::vector<std::uint8_t> type;
  std::vector<std::int32_t> cell, curve;
  for (const Node& n : msc.nodes) {
    type.push_back(static_cast<std::uint8_t>(n.type));
    cell.push_back(n.cell);
    curve.push_back(n.type == NodeType::Saddle ? in.complex.edge_curve[n.cell] : -1);
  }
  // A curve minimum's curve: the curve of any curve edge at it.
  for (int e = 0; e < in.complex.n_edges(); ++e) {
    if (!in.complex.curve_edge[e]) continue;
    for (int k = 0; k < 2; ++k) {
      const int node = msc.vertex_minimum[in.complex.topo.E(e, k)];
      if (node >= 0 && msc.nodes[node].cell == in.complex.topo.E(e, k) && curve[node] < 0)
        curve[node] = in.complex.edge_curve[e];
    }
  }
  std::vector<std::int32_t> valence(m.valence.begin(), m.valence.end());
  state.write_array("node_type", store::vector_to_npy(type));
  state.write_array("node_cell", store::vector_to_npy(cell));
  state.write_array("node_position", store::matrix_to_npy<double>(g.position));
  state.write_array("node_face", store::matrix_to_npy<std::int32_t>(g.face));
  state.write_array("node_bary", store::matrix_to_npy<double>(g.bary));
  state.write_array("node_curve", store::vector_to_npy(curve));
  state.write_array("node_valence", store::vector_to_npy(valence));
  state.write_file("layout", "layout.obj", layout_obj(g, msc), "obj");
}

void write_arcs(const MscInput& in, const MorseSmaleComplex& msc, store::StateWriter& state) {
  Eigen::MatrixXi ends(static_cast<Eigen::Index>(msc.arcs.size()), 2);
  std::vector<std::uint8_t> descending;
  for (std::size_t a = 0; a < msc.arcs.size(); ++a) {
    ends.row(a) << msc.arcs[a].saddle, msc.arcs[a].extremum;
    descending.push_back(msc.arcs[a].descending);
  }
  const ArcPolylines p = arc_polylines(in.complex, in.V, msc);
  state.write_array("arc_nodes", store::matrix_to_npy<std::int32_t>(ends));
  state.write_array("arc_descending", store::vector_to_npy(descending));
  state.write_array("arc_offsets", store::vector_to_npy(p.offsets));
  state.write_array("arc_points", store::matrix_to_npy<double>(p.points));
  std::vector<std::int32_t> ids(p.point_ids.begin(), p.point_ids.end());
  state.write_array("arc_point_ids", store::vector_to_npy(ids));
}

void write_cells(const MorseSmaleComplex& msc, store::StateWriter& state) {
  const auto n = static_cast<Eigen::Index>(msc.cells.size());
  Eigen::MatrixXi nodes = Eigen::MatrixXi::Constant(n, 4, -1), arcs = nodes;
  std::vector<std::uint8_t> kind;
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int32_t> corners;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Cell& c = msc.cells[i];
    kind.push_back(static_cast<std::uint8_t>(c.kind));
    for (std::size_t k = 0; k < c.corners.size() && k < 4; ++k) {
      nodes(i, k) = c.corners[k];
      arcs(i, k) = c.arcs[k];
    }
    corners.insert(corners.end(), c.corners.begin(), c.corners.end());
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
  }
  state.write_array("cell_nodes", store::matrix_to_npy<std::int32_t>(nodes));
  state.write_array("cell_arcs", store::matrix_to_npy<std::int32_t>(arcs));
  state.write_array("cell_kind", store::vector_to_npy(kind));
  state.write_array("cell_offsets", store::vector_to_npy(offsets));
  state.write_array("cell_corners", store::vector_to_npy(corners));
}

void fill_metrics(const MscMetrics& m, const MorseSmaleComplex& msc, store::Json& j) {
  j["n_minima"] = m.n_minima;
  j["n_saddles"] = m.n_saddles;
  j["n_maxima"] = m.n_maxima;
  j["n_nodes"] = msc.nodes.size();
  j["n_nodes_on_curves"] = m.n_nodes_on_curves;
  j["n_arcs"] = m.n_arcs;
  j["n_cells"] = m.n_cells;
  j["n_quad_cells"] = m.n_quad_cells;
  j["cells_by_kind"] = m.cells_by_kind;
  j["euler_characteristic"] = m.euler_characteristic;
  j["euler_msc"] = m.euler_msc;
  j["euler_ok"] = m.euler_msc == m.euler_characteristic;
  j["feature_coverage"] = m.feature_coverage;
  j["corners_as_nodes"] = m.corners_as_nodes;
  j["n_irregular_interior_nodes"] = m.n_irregular_interior_nodes;
  j["persistence_threshold"] = msc.persistence_threshold;
  j["n_pairs_cancelled"] = msc.n_pairs_cancelled;
  j["n_cells_repaired"] = msc.n_cells_repaired;
  j["n_curves_without_saddle"] = msc.n_curves_without_saddle;
  j["n_flat_curve_minima"] = msc.n_flat_curve_minima;
  j["n_two_arc_extrema"] = msc.n_two_arc_extrema;
  j["n_double_arcs"] = msc.n_double_arcs;
  j["warnings"] = msc.warnings;
}

/// Warns (in j["warnings"]) of a layout that cannot give the mesh lambda asks for: fewer than
/// kFewestCellsFraction of `target_quads` cells (0: not known), or a node with more than
/// kMostArcs arcs. Both happen where the QE is nearly a one-dimensional wave, as on a surface of
/// revolution: its crests are rings rather than points, and persistence cancels the critical
/// points along them (an open cylinder at 419 quads asked: 14 cells; at 400: a node of 162 arcs).
void warn_degenerate_layout(const MscMetrics& m, double target_quads, store::Json& j) {
  constexpr double kFewestCellsFraction = 0.25;
  constexpr int kMostArcs = 12;
  const std::string advice =
      ": the QE is nearly a one-dimensional wave (a surface of revolution?), whose crests are "
      "rings rather than points; ask for a few percent more or fewer quads (QUADS) or give "
      "feature curves across the rings";
  if (target_quads > 0 && m.n_cells < kFewestCellsFraction * target_quads)
    j["warnings"].push_back("the layout has " + std::to_string(m.n_cells) +
                            " cells where lambda asks for about " +
                            std::to_string(std::llround(target_quads)) + advice);
  const auto most = std::max_element(m.valence.begin(), m.valence.end());
  if (most != m.valence.end() && *most > kMostArcs)
    j["warnings"].push_back("node " + std::to_string(most - m.valence.begin()) + " has " +
                            std::to_string(*most) + " arcs (a regular node has 4)" + advice);
}

}  // namespace

MscInput read_msc_input(const store::StateReader& qe, const store::StateReader& prep) {
  MscInput in;
  in.V = store::npy_to_matrix<double>(prep.read_array("V"));
  const Eigen::MatrixXi F = store::npy_to_matrix<std::int32_t>(prep.read_array("F"));
  Eigen::MatrixXi curve_edges = store::npy_to_matrix<std::int32_t>(prep.read_array("curve_edges"));
  if (curve_edges.size() == 0) curve_edges.resize(0, 2);
  in.complex = mesh_complex(F, static_cast<int>(in.V.rows()), curve_edges,
                            to_vector(prep.read_array("corners")),
                            to_vector(prep.read_array("curve_edge_curve")));
  in.f = store::npy_to_vector<double>(qe.read_array("f"));
  return in;
}

void write_msc_state(const MscInput& in, const MorseSmaleComplex& msc, double target_quads,
                     store::StateWriter& state) {
  const MscMetrics m = msc_metrics(in.complex, in.V, msc);
  write_nodes(in, msc, m, state);
  write_arcs(in, msc, state);
  write_cells(msc, state);
  std::vector<std::int32_t> vmin(msc.vertex_minimum.begin(), msc.vertex_minimum.end());
  std::vector<std::int32_t> fmax(msc.face_maximum.begin(), msc.face_maximum.end());
  state.write_array("vertex_minimum", store::vector_to_npy(vmin));
  state.write_array("face_maximum", store::vector_to_npy(fmax));
  std::vector<std::int32_t> sector(msc.sector_cell.begin(), msc.sector_cell.end());
  state.write_array("sector_cell", store::vector_to_npy(sector));
  state.write_array("f", store::matrix_to_npy<double>(in.f));
  fill_metrics(m, msc, state.metrics());
  warn_degenerate_layout(m, target_quads, state.metrics());
  state.metrics()["n_free_curve_ends"] = in.complex.n_free_curve_ends;
}

}  // namespace specquad::msc
