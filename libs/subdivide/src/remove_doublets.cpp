#include "specquad/subdivide/remove_doublets.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <set>

#include "quad_rows.hpp"
#include "specquad/subdivide/untangle.hpp"

namespace specquad::subdivide {
namespace {

using detail::Quad;
using detail::quad_row;
using detail::set_quad_row;
using detail::starting_at;

/// The quads of a mesh while doublets are dissolved, with the live quads around each vertex.
struct EditableQuads {
  std::vector<Quad> quads;
  std::vector<char> alive;
  std::vector<std::vector<int>> vertex_quads;  ///< per vertex: its live quads
  std::multiset<Quad> present;                 ///< vertex sets (sorted) of the live quads
};

Quad sorted(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

EditableQuads editable_quads(const quadmesh::QuadMesh& m) {
  EditableQuads e;
  e.vertex_quads.resize(static_cast<std::size_t>(m.V.rows()));
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    const Quad quad{m.Q(q, 0), m.Q(q, 1), m.Q(q, 2), m.Q(q, 3)};
    e.quads.push_back(quad);
    e.alive.push_back(1);
    e.present.insert(sorted(quad));
    for (int v : quad) e.vertex_quads[v].push_back(static_cast<int>(q));
  }
  return e;
}

/// Corners, vertices with a curve id and ends of curve edges: never dissolved.
std::vector<char> pinned_vertices(const quadmesh::QuadMesh& m) {
  std::vector<char> pinned(static_cast<std::size_t>(m.V.rows()), 0);
  for (int c : m.corners) pinned[c] = 1;
  for (Eigen::Index v = 0; v < m.vertex_curve.size(); ++v)
    if (m.vertex_curve(v) >= 0) pinned[v] = 1;
  for (Eigen::Index i = 0; i < m.curve_edges.size(); ++i) pinned[m.curve_edges.data()[i]] = 1;
  return pinned;
}

/// A doublet: the two quads around its vertex and the quad they merge into.
struct Doublet {
  int kept_quad = 0;     ///< (v,a,b,c), becomes `merged`
  int dropped_quad = 0;  ///< (v,c,d,a)
  Quad merged{};         ///< (a,b,c,d)
};

/// The doublet at v, if v is in exactly two quads that share both of its edges and agree on
/// orientation.
std::optional<Doublet> doublet_at(const EditableQuads& e, int v) {
  const std::vector<int>& around = e.vertex_quads[v];
  if (around.size() != 2) return std::nullopt;
  const Quad first = starting_at(e.quads[around[0]], v);
  const Quad second = starting_at(e.quads[around[1]], v);
  if (second[1] != first[3] || second[3] != first[1]) return std::nullopt;
  return Doublet{around[0], around[1], {first[1], first[2], first[3], second[2]}};
}

/// Whether the merged quad has four different vertices and is not already a quad of the mesh.
bool can_merge(const EditableQuads& e, const Doublet& d) {
  return d.merged[1] != d.merged[3] && e.present.count(sorted(d.merged)) == 0;
}

void forget_quad(EditableQuads& e, int q) {
  e.present.erase(e.present.find(sorted(e.quads[q])));
  for (int u : e.quads[q]) std::erase(e.vertex_quads[u], q);
}

/// Replaces the doublet's two quads by the merged one; its vertex is left in no quad.
void merge(EditableQuads& e, const Doublet& d) {
  forget_quad(e, d.kept_quad);
  forget_quad(e, d.dropped_quad);
  e.alive[d.dropped_quad] = 0;
  e.quads[d.kept_quad] = d.merged;
  e.present.insert(sorted(d.merged));
  for (int u : d.merged) e.vertex_quads[u].push_back(d.kept_quad);
}

/// Per vertex: if it is a corner at which exactly one curve edge ends (a feature curve's free
/// end inside the surface), the other end of that edge; -1 elsewhere.
std::vector<int> free_curve_ends(const quadmesh::QuadMesh& m) {
  std::vector<int> degree(static_cast<std::size_t>(m.V.rows()), 0);
  std::vector<int> other(static_cast<std::size_t>(m.V.rows()), -1);
  for (Eigen::Index i = 0; i < m.curve_edges.rows(); ++i)
    for (int k = 0; k < 2; ++k) {
      ++degree[m.curve_edges(i, k)];
      other[m.curve_edges(i, k)] = m.curve_edges(i, 1 - k);
    }
  std::vector<int> end(static_cast<std::size_t>(m.V.rows()), -1);
  for (int c : m.corners)
    if (degree[c] == 1) end[c] = other[c];
  return end;
}

/// Scaled Jacobians of quads given by their vertices, on the positions of one mesh.
class QuadShape {
 public:
  explicit QuadShape(const quadmesh::QuadMesh& m) { probe_.V = m.V; }
  double operator()(const Quad& q) {
    probe_.Q.resize(1, 4);
    probe_.Q << q[0], q[1], q[2], q[3];
    return scaled_jacobian(probe_, 0);
  }

 private:
  quadmesh::QuadMesh probe_;
};

/// Whether merging the doublet gives a better quad than the worse of its two.
bool merge_improves(const EditableQuads& e, const Doublet& d, QuadShape& shape) {
  return shape(d.merged) > std::min(shape(e.quads[d.kept_quad]), shape(e.quads[d.dropped_quad]));
}

/// Dissolves doublets in passes over the vertices until a pass dissolves none; returns which
/// vertices went. A doublet at a free curve end (free_end[v] >= 0, a pinned corner) goes too if
/// the merged quad is better than the worse of the two: its curve then ends one edge earlier, at
/// free_end[v], which is not dissolved in turn (compact makes it the corner).
std::vector<char> dissolve_all(EditableQuads& e, const std::vector<char>& pinned,
                               std::vector<int> free_end, QuadShape& shape, DoubletRemoval& r) {
  std::vector<char> removed(pinned.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t v = 0; v < pinned.size(); ++v) {
      const bool curve_end = free_end[v] >= 0;
      if ((pinned[v] && !curve_end) || removed[v]) continue;
      const std::optional<Doublet> d = doublet_at(e, static_cast<int>(v));
      if (!d || !can_merge(e, *d)) continue;
      if (curve_end && !merge_improves(e, *d, shape)) continue;
      merge(e, *d);
      removed[v] = 1;
      if (curve_end) {
        ++r.n_curve_ends_removed;
        free_end[free_end[v]] = -1;  // a one-edge curve keeps its other end
      } else {
        ++r.n_removed;
      }
      changed = true;
    }
  }
  return removed;
}

/// Writes the live quads back into m and drops the removed vertices, renumbering the rest.
void compact(const EditableQuads& e, const std::vector<char>& removed, quadmesh::QuadMesh& m,
             DoubletRemoval& r) {
  std::vector<int> new_index(removed.size(), -1);
  for (std::size_t v = 0; v < removed.size(); ++v)
    if (!removed[v]) {
      new_index[v] = static_cast<int>(r.old_vertex.size());
      r.old_vertex.push_back(static_cast<int>(v));
    }
  const auto n = static_cast<Eigen::Index>(r.old_vertex.size());
  Eigen::MatrixXd V(n, 3);
  Eigen::VectorXi vertex_curve(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    V.row(i) = m.V.row(r.old_vertex[i]);
    vertex_curve(i) = m.vertex_curve(r.old_vertex[i]);
  }
  m.V = V;
  m.vertex_curve = vertex_curve;
  m.Q.resize(std::count(e.alive.begin(), e.alive.end(), 1), 4);
  Eigen::Index row = 0;
  for (std::size_t q = 0; q < e.quads.size(); ++q)
    if (e.alive[q]) {
      for (int k = 0; k < 4; ++k) m.Q(row, k) = new_index[e.quads[q][k]];
      ++row;
    }
  // A dissolved free curve end takes its curve edge with it; the edge's other end becomes the
  // curve's end and a corner in its place.
  std::vector<int> corners;
  for (int c : m.corners)
    if (!removed[c]) corners.push_back(new_index[c]);
  Eigen::Index kept = 0;
  for (Eigen::Index i = 0; i < m.curve_edges.rows(); ++i) {
    const int a = m.curve_edges(i, 0), b = m.curve_edges(i, 1);
    if (removed[a] || removed[b]) {
      const int end = removed[a] ? b : a;
      if (std::find(corners.begin(), corners.end(), new_index[end]) == corners.end())
        corners.push_back(new_index[end]);
      continue;
    }
    m.curve_edges.row(kept) << new_index[a], new_index[b];
    m.curve_edge_curve(kept) = m.curve_edge_curve(i);
    ++kept;
  }
  m.curve_edges.conservativeResize(kept, 2);
  m.curve_edge_curve.conservativeResize(kept);
  m.corners =
      Eigen::Map<const Eigen::VectorXi>(corners.data(), static_cast<Eigen::Index>(corners.size()));
}

/// An edge rotation that opens one side of a curve doublet: quads `side` and `neighbour` become
/// `first` and `second`, whose worst scaled Jacobian is `quality`.
struct Rotation {
  int side = -1, neighbour = -1;
  Quad first{}, second{};
  double quality = -2.0;
};

/// The quad other than q that has the directed edge (from, to), or -1.
int quad_with_edge(const EditableQuads& e, int q, int from, int to) {
  for (int n : e.vertex_quads[from]) {
    if (n == q) continue;
    const Quad s = starting_at(e.quads[n], from);
    if (s[1] == to) return n;
  }
  return -1;
}

/// Worst scaled Jacobian of quads a and b of m if their rows were `qa` and `qb` (m is restored).
double trial_quality(quadmesh::QuadMesh& m, int a, int b, const Quad& qa, const Quad& qb) {
  const Quad old_a = quad_row(m, a), old_b = quad_row(m, b);
  set_quad_row(m, a, qa);
  set_quad_row(m, b, qb);
  const double worst = std::min(scaled_jacobian(m, a), scaled_jacobian(m, b));
  set_quad_row(m, a, old_a);
  set_quad_row(m, b, old_b);
  return worst;
}

/// The rotation through edge k -> k+1 (k = 1 or 2) of quad `side` (corners from v), if allowed.
std::optional<Rotation> rotation_through(quadmesh::QuadMesh& m, const EditableQuads& index,
                                         const std::set<std::pair<int, int>>& curve_edges, int side,
                                         const Quad& s, int k) {
  const int p = s[k], q = s[k + 1];
  if (curve_edges.count(std::minmax(p, q))) return std::nullopt;
  if (index.vertex_quads[p].size() < 4 || index.vertex_quads[q].size() < 4) return std::nullopt;
  const int neighbour = quad_with_edge(index, side, q, p);
  if (neighbour < 0) return std::nullopt;
  const Quad n = starting_at(index.quads[neighbour], q);  // (q, p, n2, n3)
  // The hexagon from v: v, s[1..k], n2, n3, s[k+1..3].
  std::vector<int> h(s.begin(), s.begin() + k + 1);
  h.push_back(n[2]);
  h.push_back(n[3]);
  h.insert(h.end(), s.begin() + k + 1, s.end());
  std::vector<int> distinct = h;
  std::sort(distinct.begin(), distinct.end());
  if (std::adjacent_find(distinct.begin(), distinct.end()) != distinct.end()) return std::nullopt;
  Rotation r{side, neighbour, {h[0], h[1], h[2], h[3]}, {h[0], h[3], h[4], h[5]}};
  if (index.present.count(sorted(r.first)) || index.present.count(sorted(r.second)))
    return std::nullopt;
  r.quality = trial_quality(m, side, neighbour, r.first, r.second);
  return r;
}

/// Opens the side of v's curve doublet held by quad `side`, if a rotation beats the old quads.
bool open_side(quadmesh::QuadMesh& m, const std::set<std::pair<int, int>>& curve_edges, int v,
               int side) {
  const EditableQuads index = editable_quads(m);
  const Quad s = starting_at(quad_row(m, side), v);
  std::optional<Rotation> best;
  for (int k : {1, 2}) {
    const std::optional<Rotation> r = rotation_through(m, index, curve_edges, side, s, k);
    if (r && (!best || r->quality > best->quality)) best = r;
  }
  if (!best) return false;
  const double old = std::min(scaled_jacobian(m, side), scaled_jacobian(m, best->neighbour));
  if (!(best->quality > old)) return false;
  set_quad_row(m, best->side, best->first);
  set_quad_row(m, best->neighbour, best->second);
  return true;
}

}  // namespace

void open_curve_doublets(quadmesh::QuadMesh& m, DoubletRemoval& r) {
  std::set<std::pair<int, int>> curve_edges;
  for (Eigen::Index i = 0; i < m.curve_edges.rows(); ++i)
    curve_edges.insert(std::minmax(m.curve_edges(i, 0), m.curve_edges(i, 1)));
  std::vector<char> corner(static_cast<std::size_t>(m.V.rows()), 0);
  for (int c : m.corners) corner[c] = 1;
  std::vector<int> candidates;
  {
    const EditableQuads e = editable_quads(m);
    for (int v = 0; v < m.V.rows(); ++v)
      if (!corner[v] && m.vertex_curve(v) >= 0 && doublet_at(e, v)) candidates.push_back(v);
  }
  for (int v : candidates) {
    const EditableQuads e = editable_quads(m);  // an earlier opening may have changed v's quads
    if (!doublet_at(e, v)) continue;
    const std::vector<int> sides = e.vertex_quads[v];
    int rotations = 0;
    for (int side : sides) rotations += open_side(m, curve_edges, v, side);
    r.n_rotations += rotations;
    r.n_curve_opened += rotations > 0;
  }
}

DoubletRemoval remove_doublets(quadmesh::QuadMesh& mesh) {
  quadmesh::validate(mesh);
  EditableQuads e = editable_quads(mesh);
  DoubletRemoval r;
  QuadShape shape(mesh);
  const std::vector<char> removed =
      dissolve_all(e, pinned_vertices(mesh), free_curve_ends(mesh), shape, r);
  compact(e, removed, mesh, r);
  open_curve_doublets(mesh, r);
  r.n_kept = 0;
  const EditableQuads after = editable_quads(mesh);
  for (int v = 0; v < mesh.V.rows(); ++v) r.n_kept += doublet_at(after, v).has_value();
  quadmesh::validate(mesh);
  return r;
}

}  // namespace specquad::subdivide
