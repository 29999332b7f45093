#include "specquad/msc/morse_smale_complex.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "cell_values.hpp"
#include "ms_cells.hpp"
#include "specquad/core/errors.hpp"

namespace specquad::msc {
namespace {

/// Critical cells become nodes: minima (by vertex), then saddles (by edge), then maxima (by face).
void collect_nodes(const MeshComplex& c, const DiscreteGradient& g, MorseSmaleComplex& msc,
                   std::vector<int>& vertex_node, std::vector<int>& face_node) {
  vertex_node.assign(c.n_vertices(), -1);
  face_node.assign(c.n_faces(), -1);
  for (int v = 0; v < c.n_vertices(); ++v)
    if (g.vertex_critical(v)) {
      vertex_node[v] = static_cast<int>(msc.nodes.size());
      msc.nodes.push_back({NodeType::Minimum, v});
    }
  for (int e = 0; e < c.n_edges(); ++e)
    if (g.edge_critical(e)) msc.nodes.push_back({NodeType::Saddle, e});
  for (int f = 0; f < c.n_faces(); ++f)
    if (g.face_critical(f)) {
      face_node[f] = static_cast<int>(msc.nodes.size());
      msc.nodes.push_back({NodeType::Maximum, f});
    }
}

/// Every saddle's descending arcs (from both ends) and ascending arcs (into each coface).
void trace_arcs(const MeshComplex& c, const DiscreteGradient& g, MorseSmaleComplex& msc,
                const std::vector<int>& vertex_node, const std::vector<int>& face_node) {
  for (std::size_t n = 0; n < msc.nodes.size(); ++n) {
    if (msc.nodes[n].type != NodeType::Saddle) continue;
    const int s = msc.nodes[n].cell;
    for (int k = 0; k < 2; ++k) {
      std::vector<int> path = descend(c, g, c.topo.E(s, k));
      msc.arcs.push_back({static_cast<int>(n), vertex_node[path.back()], true, std::move(path)});
    }
    for (int k = 0; k < 2; ++k) {
      const int t = c.topo.EF(s, k);
      if (t < 0) continue;
      std::vector<int> path = ascend(c, g, t);
      if (face_node[path.back()] < 0)
        throw SolverError("extract-msc: the ascending path from saddle edge " + std::to_string(s) +
                          " ends at a face that is not a maximum (inconsistent gradient)");
      msc.arcs.push_back({static_cast<int>(n), face_node[path.back()], false, std::move(path)});
    }
  }
}

/// vertex_minimum and face_maximum, by following each cell's path (memoised).
void label_manifolds(const MeshComplex& c, const DiscreteGradient& g, MorseSmaleComplex& msc,
                     const std::vector<int>& vertex_node, const std::vector<int>& face_node) {
  msc.vertex_minimum.assign(c.n_vertices(), -1);
  for (int v = 0; v < c.n_vertices(); ++v) {
    std::vector<int> path;
    int x = v;
    while (msc.vertex_minimum[x] < 0 && g.vertex_edge[x] >= 0) {
      path.push_back(x);
      x = c.other_vertex(g.vertex_edge[x], x);
    }
    const int label = msc.vertex_minimum[x] >= 0 ? msc.vertex_minimum[x] : vertex_node[x];
    msc.vertex_minimum[x] = label;
    for (int p : path) msc.vertex_minimum[p] = label;
  }
  msc.face_maximum.assign(c.n_faces(), -1);
  for (int f = 0; f < c.n_faces(); ++f) {
    std::vector<int> path;
    int x = f;
    while (msc.face_maximum[x] < 0 && g.face_edge[x] >= 0) {
      path.push_back(x);
      const int next = c.other_face(g.face_edge[x], x);
      if (next < 0) break;
      x = next;
    }
    const int label = msc.face_maximum[x] >= 0 ? msc.face_maximum[x] : face_node[x];
    msc.face_maximum[x] = label;
    for (int p : path) msc.face_maximum[p] = label;
  }
}

/// A saddle on a curve next to a corner means f rises from the corner along that curve: the
/// corner is not a minimum of f there. Reported, not hidden.
void warn_about_corners(const MeshComplex& c, MorseSmaleComplex& msc) {
  for (const Node& n : msc.nodes) {
    if (n.type != NodeType::Saddle || !c.curve_edge[n.cell]) continue;
    for (int k = 0; k < 2; ++k) {
      const int v = c.topo.E(n.cell, k);
      if (c.corner[v])
        msc.warnings.push_back("curve " + std::to_string(c.edge_curve[n.cell]) +
                               ": f decreases from corner vertex " + std::to_string(v) +
                               " along the curve (saddle on edge " + std::to_string(n.cell) +
                               "); " + kCornerNotMinimum);
    }
  }
}

/// Nodes, arcs, labels and cells from the current gradient.
void build_complex(const MeshComplex& c, const DiscreteGradient& g, MorseSmaleComplex& msc) {
  msc.nodes.clear();
  msc.arcs.clear();
  msc.cells.clear();
  std::vector<int> vertex_node, face_node;
  collect_nodes(c, g, msc, vertex_node, face_node);
  trace_arcs(c, g, msc, vertex_node, face_node);
  label_manifolds(c, g, msc, vertex_node, face_node);
  detail::build_cells(c, g, msc);
}

/// The local repair rule for a degenerate cell m-s-M-s (both descending arcs of saddle s end at m,
/// enclosing a loop): an extremum inside the loop that has only the one arc to s is cancelled
/// with s, whatever its persistence. Returns the number of cells repaired.
int repair_enclosed_extrema(const MeshComplex& c, DiscreteGradient& g, MorseSmaleComplex& msc) {
  std::vector<int> valence(msc.nodes.size(), 0);
  for (const Arc& a : msc.arcs) ++valence[a.extremum];
  int repaired = 0;
  for (const Cell& cell : msc.cells) {
    if (cell.kind != CellKind::RepeatedNode && cell.kind != CellKind::Bigon) continue;
    for (const Arc& a : msc.arcs) {
      if (valence[a.extremum] != 1) continue;
      const bool in_cell =
          std::find(cell.corners.begin(), cell.corners.end(), a.saddle) != cell.corners.end() &&
          std::find(cell.corners.begin(), cell.corners.end(), a.extremum) != cell.corners.end();
      if (!in_cell) continue;
      const int saddle_edge = msc.nodes[a.saddle].cell;
      if (cancel_pair(c, g, saddle_edge, a.cells.front(), a.descending)) {
        ++repaired;
        break;
      }
      // A minimum on a curve whose only arc comes from an interior saddle: its curve has no
      // saddle of its own, so the layout cannot follow it anyway; the interior saddle takes it.
      if (a.descending && cancel_pair(c, g, saddle_edge, a.cells.front(), true, true)) {
        ++repaired;
        ++msc.n_curves_without_saddle;
        break;
      }
    }
  }
  return repaired;
}

/// A cell corner wider than this (degrees) is flat: scaled Jacobian below sin(20 deg) = 0.34.
constexpr double kFlatCornerDeg = 160.0;

/// True if node n is a saddle on a boundary or feature curve.
bool curve_saddle(const MeshComplex& c, const MorseSmaleComplex& msc, int n) {
  return msc.nodes[n].type == NodeType::Saddle && c.curve_edge[msc.nodes[n].cell];
}

/// The descending arc from saddle node s to minimum node m, if it is the only one; else nullptr.
const Arc* only_arc_between(const MorseSmaleComplex& msc, int s, int m) {
  const Arc* found = nullptr;
  for (const Arc& a : msc.arcs)
    if (a.descending && a.saddle == s && a.extremum == m) {
      if (found) return nullptr;
      found = &a;
    }
  return found;
}

/// The angle at minimum node m between the chords to the midpoints of saddle nodes s0, s1,
/// degrees.
double corner_angle_deg(const MeshComplex& c, const Eigen::MatrixXd& V,
                        const MorseSmaleComplex& msc, int m, int s0, int s1) {
  const Eigen::Vector3d p = V.row(msc.nodes[m].cell).transpose();
  const auto chord = [&](int s) {
    const int e = msc.nodes[s].cell;
    return Eigen::Vector3d(0.5 * (V.row(c.topo.E(e, 0)) + V.row(c.topo.E(e, 1))).transpose() - p);
  };
  const Eigen::Vector3d a = chord(s0), b = chord(s1);
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

/// The repair rule for a flat cell corner: in a cell m-s-M-s' whose minimum m is a curve vertex
/// (not a corner) and whose two sides at m both run along the curve (s and s' are curve
/// saddles), m has no arc into that cell's side of the curve. Where the curve is about straight
/// there (the chords from m to s and s' meet at more than kFlatCornerDeg) the quad would have a
/// corner of about 180 degrees, so m is cancelled with the one of s, s' nearer to it in f (along
/// the curve, not across strata); the cell then merges with its neighbour across the other
/// saddle's arc into a quad. Where the curve bends, the corner is kept (cancelling would lengthen
/// the chord along a curved feature). Returns the number of minima cancelled.
int repair_flat_curve_minima(const MeshComplex& c, const Eigen::MatrixXd& V,
                             const Eigen::VectorXd& f, DiscreteGradient& g,
                             MorseSmaleComplex& msc) {
  int repaired = 0;
  std::vector<char> touched(msc.nodes.size(), 0);
  for (const Cell& cell : msc.cells) {
    if (cell.kind != CellKind::Quad) continue;
    const int m = cell.corners[0], s0 = cell.corners[1], s1 = cell.corners[3];
    const int v = msc.nodes[m].cell;
    if (msc.nodes[m].type != NodeType::Minimum || !c.curve_vertex[v] || c.corner[v]) continue;
    if (!curve_saddle(c, msc, s0) || !curve_saddle(c, msc, s1)) continue;
    if (touched[m] || touched[s0] || touched[s1]) continue;  // the complex changed there
    if (corner_angle_deg(c, V, msc, m, s0, s1) <= kFlatCornerDeg) continue;
    const auto rise = [&](int s) { return detail::edge_value(c, f, msc.nodes[s].cell) - f(v); };
    int first = s0, second = s1;
    if (rise(s1) < rise(s0)) std::swap(first, second);
    for (int s : {first, second}) {
      const Arc* arc = only_arc_between(msc, s, m);
      if (arc && cancel_pair(c, g, msc.nodes[s].cell, arc->cells.front(), true)) {
        touched[m] = touched[s] = 1;
        ++repaired;
        break;
      }
    }
  }
  return repaired;
}

/// f at a node: its vertex (minimum), the higher end of its edge (saddle), or the highest corner
/// of its face (maximum).
double node_value(const MeshComplex& c, const Eigen::VectorXd& f, const Node& n) {
  if (n.type == NodeType::Minimum) return f(n.cell);
  if (n.type == NodeType::Saddle) return detail::edge_value(c, f, n.cell);
  return detail::face_value(c, f, n.cell);
}

/// Tries each arc's saddle-extremum pair in the order given and cancels the first it can (neither
/// node touched yet in this round); marks both nodes touched. Returns whether one was cancelled.
bool cancel_first(const MeshComplex& c, DiscreteGradient& g, const MorseSmaleComplex& msc,
                  const std::vector<const Arc*>& arcs, std::vector<char>& touched) {
  for (const Arc* a : arcs) {
    if (touched[a->saddle] || touched[a->extremum]) continue;
    if (cancel_pair(c, g, msc.nodes[a->saddle].cell, a->cells.front(), a->descending)) {
      touched[a->saddle] = touched[a->extremum] = 1;
      return true;
    }
  }
  return false;
}

/// The repair rule for an extremum with two arcs: its two cells share both of its sides' far
/// ends, so the quad mesh gets a doublet (two quads sharing two edges, one with a corner of 180
/// degrees or more). The extremum is cancelled with the one of its two saddles nearer in f
/// (never across strata, never a corner). Minima on curves are left to
/// repair_flat_curve_minima: a boundary minimum has two arcs wherever no interior arc reaches it,
/// and on a bend that corner is a good one. Returns the number cancelled.
int repair_two_arc_extrema(const MeshComplex& c, const Eigen::VectorXd& f, DiscreteGradient& g,
                           MorseSmaleComplex& msc) {
  std::vector<std::vector<const Arc*>> arcs_of(msc.nodes.size());
  for (const Arc& a : msc.arcs) arcs_of[a.extremum].push_back(&a);
  std::vector<char> touched(msc.nodes.size(), 0);
  int repaired = 0;
  for (std::size_t n = 0; n < msc.nodes.size(); ++n) {
    if (arcs_of[n].size() != 2 || touched[n]) continue;
    if (msc.nodes[n].type == NodeType::Minimum && c.curve_vertex[msc.nodes[n].cell]) continue;
    const Arc* a0 = arcs_of[n][0];
    const Arc* a1 = arcs_of[n][1];
    if (a0->saddle == a1->saddle || touched[a0->saddle] || touched[a1->saddle]) continue;
    const double fn = node_value(c, f, msc.nodes[n]);
    const auto gap = [&](const Arc* a) {
      return std::abs(node_value(c, f, msc.nodes[a->saddle]) - fn);
    };
    if (gap(a1) < gap(a0)) std::swap(a0, a1);
    repaired += cancel_first(c, g, msc, {a0, a1}, touched);
  }
  return repaired;
}

/// The repair rule for a double arc: a saddle whose two descending arcs end at the same minimum
/// (or whose two ascending arcs end at the same maximum) along different paths joins those two
/// nodes twice. The layout is a quad mesh over the nodes, so the two arcs would become one edge
/// with four quads on it (not a manifold; Catmull-Clark and the exports refuse it). The saddle is
/// cancelled with one of its two extrema of the other kind, the nearer in f first (never across
/// strata, never a corner); the loop of the double arc goes with it. Returns the number cancelled.
int repair_double_arcs(const MeshComplex& c, const Eigen::VectorXd& f, DiscreteGradient& g,
                       MorseSmaleComplex& msc) {
  std::vector<std::vector<const Arc*>> arcs_of(msc.nodes.size());
  for (const Arc& a : msc.arcs) arcs_of[a.saddle].push_back(&a);
  std::vector<char> touched(msc.nodes.size(), 0);
  int repaired = 0;
  for (std::size_t s = 0; s < msc.nodes.size(); ++s) {
    if (msc.nodes[s].type != NodeType::Saddle || touched[s]) continue;
    std::vector<const Arc*> down, up;
    for (const Arc* a : arcs_of[s]) (a->descending ? down : up).push_back(a);
    const bool double_down = down.size() == 2 && down[0]->extremum == down[1]->extremum;
    const bool double_up = up.size() == 2 && up[0]->extremum == up[1]->extremum;
    if (double_down == double_up) continue;  // neither, or both (nothing left to cancel with)
    std::vector<const Arc*> other = double_down ? up : down;
    const double fs = node_value(c, f, msc.nodes[s]);
    const auto gap = [&](const Arc* a) {
      return std::abs(node_value(c, f, msc.nodes[a->extremum]) - fs);
    };
    std::sort(other.begin(), other.end(),
              [&](const Arc* a, const Arc* b) { return gap(a) < gap(b); });
    repaired += cancel_first(c, g, msc, other, touched);
  }
  return repaired;
}

}  // namespace

std::string cell_kind_name(CellKind k) {
  switch (k) {
    case CellKind::Quad:
      return "quad";
    case CellKind::RepeatedNode:
      return "repeated_node";
    case CellKind::Bigon:
      return "bigon";
    case CellKind::Polygon:
      return "polygon";
    case CellKind::NoSaddle:
      return "no_saddle";
  }
  return "unknown";
}

MorseSmaleComplex morse_smale_complex(const MeshComplex& c, const Eigen::VectorXd& f,
                                      const MscOptions& o, const Eigen::VectorXd* amplitude,
                                      const Eigen::MatrixXd* V) {
  if (f.size() != c.n_vertices())
    throw InvalidInput("extract-msc: f has " + std::to_string(f.size()) + " values for " +
                       std::to_string(c.n_vertices()) + " vertices");
  if (!f.allFinite()) throw InvalidInput("extract-msc: f has a non-finite value");
  MorseSmaleComplex msc;
  DiscreteGradient g = discrete_gradient(c, vertex_ranks(f));
  msc.persistence_threshold = o.persistence * (f.maxCoeff() - f.minCoeff());
  if (amplitude && amplitude->size() != f.size())
    throw InvalidInput("extract-msc: the local amplitude has " + std::to_string(amplitude->size()) +
                       " values for " + std::to_string(f.size()) + " vertices");
  msc.n_pairs_cancelled = simplify_by_persistence(c, f, msc.persistence_threshold, g,
                                                  o.local_persistence ? amplitude : nullptr);
  build_complex(c, g, msc);
  // Each round applies one kind of rule (the first that finds something), then rebuilds; the
  // kinds take turns, so a model with many repairs needs a few rounds per kind.
  constexpr int kMaxRepairRounds = 16;
  bool settled = !o.repair;
  for (int round = 0; !settled && round < kMaxRepairRounds; ++round) {
    const int repaired = repair_enclosed_extrema(c, g, msc);
    const int flat = repaired == 0 && V ? repair_flat_curve_minima(c, *V, f, g, msc) : 0;
    const int two_arc = repaired + flat == 0 ? repair_two_arc_extrema(c, f, g, msc) : 0;
    const int doubled = repaired + flat + two_arc == 0 ? repair_double_arcs(c, f, g, msc) : 0;
    settled = repaired + flat + two_arc + doubled == 0;
    if (settled) break;
    msc.n_cells_repaired += repaired + flat + two_arc + doubled;
    msc.n_two_arc_extrema += two_arc;
    msc.n_double_arcs += doubled;
    msc.n_flat_curve_minima += flat;
    build_complex(c, g, msc);
  }
  if (!settled)
    msc.warnings.push_back("the layout repairs had not settled after " +
                           std::to_string(kMaxRepairRounds) +
                           " rounds; the cells may still hold doublets or double arcs");
  warn_about_corners(c, msc);
  return msc;
}

}  // namespace specquad::msc
