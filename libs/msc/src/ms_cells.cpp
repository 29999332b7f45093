// Cells of the Morse-Smale complex. Each triangle t is split into six small triangles
// (v, e, t): corner v, half of edge e at v, barycentre of t. Descending arcs run along mesh edges
// (cutting the small triangles on either side of the edge apart), ascending arcs through
// edge-midpoint/barycentre segments (cutting the two small triangles of t at e apart). The
// connected components of what is left are the cells. Around each saddle edge the four small
// triangles touching its midpoint lie in the four cells around the saddle, and tell each cell
// which corners follow each other counter-clockwise.
#include "ms_cells.hpp"

#include <array>
#include <map>
#include <tuple>

#include "specquad/core/disjoint_sets.hpp"

namespace specquad::msc::detail {
namespace {

/// Small triangle (t, slot k, end j): j = 0 at F(t,k), j = 1 at F(t,k+1).
int small(int t, int k, int j) {
  return 6 * t + 2 * k + j;
}

int slot_of(const MeshComplex& c, int t, int e) {
  for (int k = 0; k < 3; ++k)
    if (c.topo.FE(t, k) == e) return k;
  return -1;
}

/// Which arcs cut where: primal[e] for descending arcs along edge e, dual[e][i] for an ascending
/// arc through the segment from e's midpoint to the barycentre of its face EF(e, i).
struct Cuts {
  std::vector<char> primal;
  std::vector<std::array<char, 2>> dual;
};

Cuts arc_cuts(const MeshComplex& c, const DiscreteGradient& g, const MorseSmaleComplex& msc) {
  Cuts cuts{std::vector<char>(c.n_edges(), 0),
            std::vector<std::array<char, 2>>(c.n_edges(), {0, 0})};
  auto cut_dual = [&](int e, int t) { cuts.dual[e][c.topo.EF(e, 0) == t ? 0 : 1] = 1; };
  for (const Arc& arc : msc.arcs) {
    const int s = msc.nodes[arc.saddle].cell;
    if (arc.descending) {
      cuts.primal[s] = 1;
      for (std::size_t i = 0; i + 1 < arc.cells.size(); ++i)
        cuts.primal[g.vertex_edge[arc.cells[i]]] = 1;
    } else {
      cut_dual(s, arc.cells[0]);
      for (std::size_t i = 0; i + 1 < arc.cells.size(); ++i) {
        const int e = g.face_edge[arc.cells[i]];
        cut_dual(e, arc.cells[i]);
        cut_dual(e, arc.cells[i + 1]);
      }
    }
  }
  return cuts;
}

/// Connected components of the small triangles; returns a cell id per small triangle.
std::vector<int> components(const MeshComplex& c, const Cuts& cuts, int& n_cells) {
  DisjointSets uf(6 * c.n_faces());
  for (int t = 0; t < c.n_faces(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int e = c.topo.FE(t, k);
      if (!cuts.dual[e][c.topo.EF(e, 0) == t ? 0 : 1]) uf.unite(small(t, k, 0), small(t, k, 1));
      uf.unite(small(t, k, 0), small(t, (k + 2) % 3, 1));  // around corner F(t,k)
      const int u = c.other_face(e, t);
      if (u < 0 || u < t || cuts.primal[e]) continue;
      const int ku = slot_of(c, u, e);
      // Consistent orientation: u traverses e the other way, so its end 0 is t's end 1.
      uf.unite(small(t, k, 0), small(u, ku, 1));
      uf.unite(small(t, k, 1), small(u, ku, 0));
    }
  std::vector<int> id(static_cast<std::size_t>(6 * c.n_faces()), -1),
      root_id(static_cast<std::size_t>(6 * c.n_faces()), -1);
  n_cells = 0;
  for (int s = 0; s < 6 * c.n_faces(); ++s) {
    const int r = uf.find(s);
    if (root_id[r] < 0) root_id[r] = n_cells++;
    id[s] = root_id[r];
  }
  return id;
}

/// One corner of a cell at a saddle: the cell's boundary runs from -> saddle -> to (CCW).
struct Turn {
  int from, saddle, to, arc_in, arc_out;
};

void classify(MorseSmaleComplex& msc, const std::vector<std::vector<Turn>>& turns) {
  msc.cells.resize(turns.size());
  for (std::size_t id = 0; id < turns.size(); ++id) {
    Cell& cell = msc.cells[id];
    const auto& ts = turns[id];
    if (ts.empty()) {
      cell.kind = CellKind::NoSaddle;
      continue;
    }
    // Chain the turns: each ends where the next begins.
    std::vector<char> used(ts.size(), 0);
    std::size_t k = 0;
    for (std::size_t i = 0; i < ts.size(); ++i)
      if (msc.nodes[ts[i].from].type == NodeType::Minimum) {
        k = i;
        break;
      }
    bool closed = true;
    for (std::size_t n = 0; n < ts.size(); ++n) {
      used[k] = 1;
      cell.corners.push_back(ts[k].from);
      cell.arcs.push_back(ts[k].arc_in);
      cell.corners.push_back(ts[k].saddle);
      cell.arcs.push_back(ts[k].arc_out);
      std::size_t next = ts.size();
      for (std::size_t j = 0; j < ts.size(); ++j)
        if (!used[j] && ts[j].from == ts[k].to) {
          next = j;
          break;
        }
      if (next == ts.size()) {
        closed = (n + 1 == ts.size()) && ts[k].to == cell.corners.front();
        break;
      }
      k = next;
    }
    for (int node : cell.corners) {
      if (msc.nodes[node].type == NodeType::Minimum) cell.minimum = node;
      if (msc.nodes[node].type == NodeType::Maximum) cell.maximum = node;
    }
    std::map<int, int> count;
    for (int node : cell.corners) ++count[node];
    const bool repeated = static_cast<int>(count.size()) < static_cast<int>(cell.corners.size());
    if (!closed || cell.corners.size() > 4)
      cell.kind = CellKind::Polygon;
    else if (cell.corners.size() < 4)
      cell.kind = CellKind::Bigon;
    else
      cell.kind = repeated ? CellKind::RepeatedNode : CellKind::Quad;
  }
}

}  // namespace

void build_cells(const MeshComplex& c, const DiscreteGradient& g, MorseSmaleComplex& msc) {
  const Cuts cuts = arc_cuts(c, g, msc);
  int n_cells = 0;
  const std::vector<int> cell_of = components(c, cuts, n_cells);
  // Arcs of each saddle, by where they start (an edge end for descending, a coface for ascending).
  std::map<std::tuple<int, int, bool>, int> arc_at;  // (saddle node, start, descending) -> arc
  for (std::size_t a = 0; a < msc.arcs.size(); ++a)
    arc_at[{msc.arcs[a].saddle, msc.arcs[a].cells.front(), msc.arcs[a].descending}] =
        static_cast<int>(a);
  std::vector<std::vector<Turn>> turns(static_cast<std::size_t>(n_cells));
  for (std::size_t node = 0; node < msc.nodes.size(); ++node) {
    if (msc.nodes[node].type != NodeType::Saddle) continue;
    const int s = msc.nodes[node].cell, sn = static_cast<int>(node);
    for (int i = 0; i < 2; ++i) {
      const int t = c.topo.EF(s, i);
      if (t < 0) continue;
      const int k = slot_of(c, t, s);
      // In t, the edge runs from p = F(t,k) to q = F(t,k+1); t lies to its left. CCW around the
      // midpoint: q, t, p. The small triangle at q is in the cell entered from t's maximum and
      // left towards q's minimum; the one at p the other way round.
      const int p = c.F(t, k), q = c.F(t, (k + 1) % 3);
      const int to_max = arc_at.at({sn, t, false});
      const int to_p = arc_at.at({sn, p, true}), to_q = arc_at.at({sn, q, true});
      const int M = msc.arcs[to_max].extremum;
      turns[cell_of[small(t, k, 1)]].push_back({M, sn, msc.arcs[to_q].extremum, to_max, to_q});
      turns[cell_of[small(t, k, 0)]].push_back({msc.arcs[to_p].extremum, sn, M, to_p, to_max});
    }
  }
  classify(msc, turns);
  msc.sector_cell = cell_of;
}

}  // namespace specquad::msc::detail
