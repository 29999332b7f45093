#include "specquad/param/cell_patches.hpp"

#include <algorithm>
#include <string>

#include "specquad/core/errors.hpp"

namespace specquad::param {
namespace {

bool is_boundary_half_edge(const BarycentricSubdivision& bs, const std::vector<int>& cell, int s,
                           int i) {
  const int u = bs.twin_triangle(s, i);
  return u < 0 || cell[u] != cell[s];
}

/// The boundary half-edge that follows (s, i) around the cell: turn around its end point
/// inside the cell until a boundary half-edge starts there.
std::pair<int, int> next_boundary(const BarycentricSubdivision& bs, const std::vector<int>& cell,
                                  int s, int i) {
  int t = s, e = (i + 1) % 3;  // the half-edge of t that starts at the end of (s, i)
  for (int guard = 0; guard < 1 << 20; ++guard) {
    if (is_boundary_half_edge(bs, cell, t, e)) return {t, e};
    const int u = bs.twin_triangle(t, e), ue = bs.twin_edge(t, e);
    t = u, e = (ue + 1) % 3;
  }
  throw InvalidInput("param-relax: a cell boundary does not close (corrupt sector_cell)");
}

/// A cell that cannot be parameterised onto the square, with the reason.
struct CellProblem {
  std::string what;
};

[[noreturn]] void not_a_quad(int c, const std::string& why) {
  throw CellProblem{"cell " + std::to_string(c) + " " + why};
}

void trace_loop(const BarycentricSubdivision& bs, const QuadLayout& layout, int c,
                const std::vector<std::pair<int, int>>& boundary, CellPatch& p) {
  const int start_point = layout.corner(c, 0);
  int s = -1, i = -1;
  for (const auto& [bs_s, bs_i] : boundary)
    if (bs.T(bs_s, bs_i) == start_point) s = bs_s, i = bs_i;
  if (s < 0) not_a_quad(c, "does not touch its minimum's point");
  for (std::size_t n = 0; n <= boundary.size(); ++n) {
    p.loop.push_back(bs.T(s, i));
    p.loop_triangle.push_back(s);
    p.loop_edge.push_back(i);
    std::tie(s, i) = next_boundary(bs, layout.sector_cell, s, i);
    if (bs.T(s, i) == start_point) break;
  }
  if (p.loop.size() != boundary.size())
    not_a_quad(c, "has " + std::to_string(boundary.size() - p.loop.size()) +
                      " boundary edges off its outer loop (holes or pinches)");
  int k = 0;
  for (std::size_t n = 0; n < p.loop.size(); ++n)
    if (k < 4 && p.loop[n] == layout.corner(c, k))
      p.corner_index[k++] = static_cast<int>(n);
    else
      for (int j = 0; j < 4; ++j)
        if (p.loop[n] == layout.corner(c, j)) not_a_quad(c, "meets its nodes out of order");
  if (k != 4) not_a_quad(c, "does not pass through its four nodes");
  p.corner_index[4] = static_cast<int>(p.loop.size());
}

void invalidate(CellPatch& p, const std::string& why) {
  p.valid = false;
  p.problem = why;
  p.loop.clear();
  p.loop_triangle.clear();
  p.loop_edge.clear();
  p.neighbour = {};
}

/// The cells across each side (a side may run partly along the surface boundary, where arcs
/// merged onto it, or along two cells where a merged tail could not be unzipped).
void set_neighbours(const BarycentricSubdivision& bs, const CellPatches& out, CellPatch& p) {
  p.neighbour = {};
  p.neighbours = {};
  for (std::size_t n = 0; n < p.loop.size(); ++n) {
    const int k = p.side_of(static_cast<int>(n));
    const int u = bs.twin_triangle(p.loop_triangle[n], p.loop_edge[n]);
    if (u < 0 || !out.cells[out.triangle_cell[u]].valid) continue;
    const SideNeighbour nb{out.triangle_cell[u],
                           out.half_edge_side(u, bs.twin_edge(p.loop_triangle[n], p.loop_edge[n]))};
    auto& list = p.neighbours[k];
    if (std::none_of(list.begin(), list.end(), [&](const SideNeighbour& x) {
          return x.cell == nb.cell && x.side == nb.side;
        }))
      list.push_back(nb);
  }
  for (int k = 0; k < 4; ++k)
    if (p.neighbours[k].size() == 1) p.neighbour[k] = p.neighbours[k][0];
}

}  // namespace

int node_point(const BarycentricSubdivision& bs, int node_type, int node_cell) {
  if (node_type == 0) return node_cell;
  if (node_type == 1) return bs.edge_vertex(node_cell);
  return bs.face_vertex(node_cell);
}

int CellPatch::side_of(int i) const {
  int k = 0;
  while (k < 3 && i >= corner_index[k + 1]) ++k;
  return k;
}

CellPatches cell_patches(const BarycentricSubdivision& bs, const QuadLayout& layout) {
  const int n_cells = static_cast<int>(layout.cell_nodes.rows());
  if (static_cast<int>(layout.sector_cell.size()) != bs.n_triangles())
    throw InvalidInput("param-relax: sector_cell has " + std::to_string(layout.sector_cell.size()) +
                       " entries, expected " + std::to_string(bs.n_triangles()));
  CellPatches out;
  out.cells.resize(n_cells);
  out.half_edge_side = Eigen::MatrixXi::Constant(bs.n_triangles(), 3, -1);
  std::vector<std::vector<std::pair<int, int>>> boundary(n_cells);
  for (int s = 0; s < bs.n_triangles(); ++s) {
    const int c = layout.sector_cell[s];
    if (c < 0 || c >= n_cells) throw InvalidInput("param-relax: sector_cell out of range");
    out.cells[c].triangles.push_back(s);
    for (int i = 0; i < 3; ++i)
      if (is_boundary_half_edge(bs, layout.sector_cell, s, i)) boundary[c].push_back({s, i});
  }
  out.triangle_cell = layout.sector_cell;
  for (int c = 0; c < n_cells; ++c) {
    CellPatch& p = out.cells[c];
    try {
      if (layout.cell_nodes.row(c).minCoeff() < 0) not_a_quad(c, "has fewer than four corners");
      trace_loop(bs, layout, c, boundary[c], p);
    } catch (const CellProblem& e) {
      invalidate(p, e.what);
    }
  }
  // A cell bordering an invalid one stays valid, with no neighbour on that stretch.
  for (auto& p : out.cells)
    for (std::size_t n = 0; p.valid && n < p.loop.size(); ++n)
      out.half_edge_side(p.loop_triangle[n], p.loop_edge[n]) = p.side_of(static_cast<int>(n));
  for (auto& p : out.cells)
    if (p.valid) set_neighbours(bs, out, p);
  return out;
}

}  // namespace specquad::param
