#include "specquad/param/merged_arcs.hpp"

#include <algorithm>

namespace specquad::param {
namespace {

bool touches(const PointCorners& pt, const std::vector<int>& cell, int x, int c) {
  bool found = false;
  pt.for_each(x, [&](int corner) {
    const int s = corner / 3;
    found = found || cell[s] == c;
  });
  return found;
}

bool has_corner(const BarycentricSubdivision& bs, int s, int x) {
  return bs.T(s, 0) == x || bs.T(s, 1) == x || bs.T(s, 2) == x;
}

/// The common end of two paths that both end at the same point: [w, ..., end].
std::vector<int> common_tail(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> tail;
  auto ia = a.rbegin(), ib = b.rbegin();
  while (ia != a.rend() && ib != b.rend() && *ia == *ib) tail.push_back(*ia++), ++ib;
  std::reverse(tail.begin(), tail.end());
  return tail;
}

/// The donor's small triangles along its side of the tail: all of them at the tail's points
/// before its end, and at the end (the node) the one on the tail's last edge.
std::vector<int> strip_of(const BarycentricSubdivision& bs, const PointCorners& pt,
                          const std::vector<int>& tail, int donor, const std::vector<int>& cell) {
  std::vector<int> strip;
  for (std::size_t i = 0; i + 1 < tail.size(); ++i)
    pt.for_each(tail[i], [&](int corner) {
      const int s = corner / 3;
      if (cell[s] == donor) strip.push_back(s);
    });
  const int last = tail.back(), before = tail[tail.size() - 2];
  pt.for_each(last, [&](int corner) {
    const int s = corner / 3;
    if (cell[s] == donor && has_corner(bs, s, before)) strip.push_back(s);
  });
  return strip;
}

/// Small triangles of `donor` at x that are not in `strip`.
int kept_at(const PointCorners& pt, const std::vector<int>& cell, int x, int donor,
            const std::vector<int>& strip) {
  int kept = 0;
  pt.for_each(x, [&](int corner) {
    const int s = corner / 3;
    kept += cell[s] == donor && std::find(strip.begin(), strip.end(), s) == strip.end();
  });
  return kept;
}

/// The cells next to c at its merge point w across an arc that is not a boundary or feature
/// curve: the cells along the tail on c's side (a strip from across a curve would put the
/// curve inside c).
std::vector<int> donors(const BarycentricSubdivision& bs, const PointCorners& pt, int w, int c,
                        const std::vector<char>& curve_edge, const std::vector<int>& cell) {
  std::vector<int> out;
  pt.for_each(w, [&](int corner) {
    const int s = corner / 3;
    if (cell[s] != c) return;
    for (int i = 0; i < 3; ++i) {
      if (bs.T(s, i) != w) continue;
      for (const int e : {i, (i + 2) % 3}) {
        const int u = bs.twin_triangle(s, e);
        if (u < 0 || cell[u] == c) continue;
        if (e == 0 && curve_edge[bs.mesh_edge(s)]) continue;
        if (std::find(out.begin(), out.end(), cell[u]) == out.end()) out.push_back(cell[u]);
      }
    }
  });
  return out;
}

/// Gives cell c the small triangles along one side of the tail, taken from whichever cell on
/// either side of it keeps most of its own triangles at the node.
bool unzip(const BarycentricSubdivision& bs, const PointCorners& pt, const std::vector<int>& tail,
           int c, const std::vector<char>& curve_edge, std::vector<int>& cell) {
  if (tail.size() < 2) return false;
  const std::vector<int> candidates = donors(bs, pt, tail.front(), c, curve_edge, cell);
  int best_kept = 0;
  std::vector<int> best;
  for (int donor : candidates) {
    std::vector<int> strip = strip_of(bs, pt, tail, donor, cell);
    const int kept = kept_at(pt, cell, tail.back(), donor, strip);
    const bool reaches = !strip.empty() && has_corner(bs, strip.back(), tail.back());
    if (reaches && kept > best_kept) best_kept = kept, best = std::move(strip);
  }
  for (int s : best) cell[s] = c;
  return !best.empty();
}

}  // namespace

std::vector<std::vector<int>> arc_paths(const mesh::EdgeTopology& topo, int n_vertices,
                                        const std::vector<std::int64_t>& offsets,
                                        const std::vector<int>& point_ids) {
  std::vector<std::vector<int>> paths;
  for (std::size_t a = 0; a + 1 < offsets.size(); ++a) {
    std::vector<int> p;
    for (std::int64_t i = offsets[a]; i < offsets[a + 1]; ++i) {
      const int x = point_ids[i];
      // Two consecutive mesh vertices: a descending arc's edge; insert its midpoint.
      if (!p.empty() && p.back() < n_vertices && x < n_vertices)
        p.push_back(n_vertices + topo.find(p.back(), x));
      p.push_back(x);
    }
    paths.push_back(std::move(p));
  }
  return paths;
}

UnzipResult unzip_merged_arcs(const BarycentricSubdivision& bs, const Eigen::MatrixXi& cell_arcs,
                              const std::vector<std::vector<int>>& paths,
                              const std::vector<char>& curve_edge, QuadLayout& layout) {
  const PointCorners pt = point_corners(bs);
  UnzipResult r;
  layout.corner_point.resize(layout.cell_nodes.rows(), 4);
  for (Eigen::Index c = 0; c < layout.cell_nodes.rows(); ++c)
    for (int k = 0; k < 4; ++k)
      layout.corner_point(c, k) = layout.node_point[layout.cell_nodes(c, k)];
  for (Eigen::Index c = 0; c < layout.cell_nodes.rows(); ++c)
    for (int k = 0; k < 4; ++k) {
      const int x = layout.node_point[layout.cell_nodes(c, k)];
      if (touches(pt, layout.sector_cell, x, static_cast<int>(c))) continue;
      const int a_prev = cell_arcs(c, (k + 3) % 4), a_next = cell_arcs(c, k);
      if (a_prev < 0 || a_next < 0) continue;
      const std::vector<int>& p = paths[a_prev];
      const std::vector<int>& q = paths[a_next];
      if (p.empty() || q.empty() || p.back() != x || q.back() != x) continue;
      const std::vector<int> tail = common_tail(p, q);
      if (unzip(bs, pt, tail, static_cast<int>(c), curve_edge, layout.sector_cell)) {
        ++r.n_unzipped;
      } else if (tail.size() >= 2) {
        layout.corner_point(c, k) = tail.front();
        r.moved_corner_points.push_back(tail.front());
      }
    }
  return r;
}

}  // namespace specquad::param
