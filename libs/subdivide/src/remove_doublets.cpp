#include "specquad/subdivide/remove_doublets.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <set>

namespace specquad::subdivide {
namespace {

using Quad = std::array<int, 4>;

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

/// Quad q with its corners rotated so that v comes first (v must be a corner of q).
Quad starting_at(const Quad& q, int v) {
  Quad r = q;
  std::rotate(r.begin(), std::find(r.begin(), r.end(), v), r.end());
  return r;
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

/// Dissolves doublets in passes over the vertices until a pass dissolves none; returns which
/// vertices went.
std::vector<char> dissolve_all(EditableQuads& e, const std::vector<char>& pinned,
                               DoubletRemoval& r) {
  std::vector<char> removed(pinned.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t v = 0; v < pinned.size(); ++v) {
      if (pinned[v] || removed[v]) continue;
      const std::optional<Doublet> d = doublet_at(e, static_cast<int>(v));
      if (!d || !can_merge(e, *d)) continue;
      merge(e, *d);
      removed[v] = 1;
      ++r.n_removed;
      changed = true;
    }
  }
  for (std::size_t v = 0; v < pinned.size(); ++v)
    if (!removed[v] && doublet_at(e, static_cast<int>(v))) ++r.n_kept;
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
  for (Eigen::Index i = 0; i < m.curve_edges.size(); ++i)
    m.curve_edges.data()[i] = new_index[m.curve_edges.data()[i]];
  for (int& v : m.corners) v = new_index[v];
}

}  // namespace

DoubletRemoval remove_doublets(quadmesh::QuadMesh& mesh) {
  quadmesh::validate(mesh);
  EditableQuads e = editable_quads(mesh);
  DoubletRemoval r;
  const std::vector<char> removed = dissolve_all(e, pinned_vertices(mesh), r);
  compact(e, removed, mesh, r);
  quadmesh::validate(mesh);
  return r;
}

}  // namespace specquad::subdivide
